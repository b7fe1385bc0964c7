"""Training on real patches: loss goes down, resume after kill -9 is exact, DDP matches."""

import csv
import os
import signal
import subprocess
import sys
import time

import pytest
import torch
from safetensors.torch import load_file

from terrasketch.data.dataset import PairDataset
from terrasketch.errors import TerrasketchError
from terrasketch.models import TopoVAE, VAEConfig, vae_loss
from terrasketch.train import load_config, run
from terrasketch.train.checkpoint import load_state


def _cfg(dataset, **vae):
    cfg = load_config("tiny")
    cfg.dataset = str(dataset)
    for k, v in vae.items():
        setattr(cfg.vae, k, v)
    return cfg


def test_a_few_steps_on_real_patches_lower_the_loss(tiny_dataset):
    torch.manual_seed(0)
    ds = PairDataset(tiny_dataset, "train", augment=False)
    maps = torch.stack([ds[i][0] for i in range(8)])
    vae = TopoVAE(VAEConfig(image_size=64, width=0.125, latent_dim=16)).train()
    opt = torch.optim.Adam(vae.parameters(), lr=1e-3)
    losses = []
    for _ in range(15):
        logits, mu, logvar = vae(maps, return_logits=True)
        loss = vae_loss(logits, maps, mu, logvar, reduction="mean")["total"]
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert losses[-1] < 0.9 * losses[0], losses


def test_run_writes_logs_grids_checkpoint_and_model(tiny_dataset, tmp_path):
    history = run(_cfg(tiny_dataset), tmp_path / "run", progress=False)
    assert len(history["vae"]) == 2 and len(history["gan"]) == 2
    rows = list(csv.DictReader(open(tmp_path / "run" / "gan_log.csv")))
    assert [int(r["epoch"]) for r in rows] == [1, 2]
    assert {"d_loss", "g_adv", "g_l1", "val_l1"} <= set(rows[0])
    assert (tmp_path / "run" / "val" / "gan-epoch-002.png").exists()
    for part in ("vae", "generator"):
        assert (tmp_path / "run" / "model" / part / "model.safetensors").exists()
    state = load_state(tmp_path / "run")
    assert state["history"] == history
    with pytest.raises(TerrasketchError, match="--resume"):
        run(_cfg(tiny_dataset), tmp_path / "run", progress=False)


def _train_cmd(config, out, *extra):
    return [sys.executable, "-m", "terrasketch", "train", str(config), "-o", str(out), "--quiet", *extra]


def _weights(run_dir):
    return {part: load_file(run_dir / "model" / part / "model.safetensors")
            for part in ("vae", "generator")}


@pytest.mark.slow
def test_resume_after_kill_9_ends_with_the_same_weights(tiny_dataset, tmp_path):
    import json
    cfg = _cfg(tiny_dataset)
    cfg.vae.epochs, cfg.gan.epochs = 3, 3
    path = tmp_path / "cfg.json"
    path.write_text(json.dumps(cfg.to_dict()))
    env = dict(os.environ, OMP_NUM_THREADS="1")
    # the uninterrupted run goes on beside the one that is killed (one thread each)
    straight = subprocess.Popen(_train_cmd(path, tmp_path / "straight"), env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)

    proc = subprocess.Popen(_train_cmd(path, tmp_path / "killed"), env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    ckpt = tmp_path / "killed" / "checkpoint.pt"
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None:
        if ckpt.exists():
            try:
                if len(load_state(tmp_path / "killed")["history"]["vae"]) >= 2:
                    break
            except TerrasketchError:
                pass
        time.sleep(0.05)
    assert proc.poll() is None, "training ended before it could be killed"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    done = load_state(tmp_path / "killed")["history"]
    assert len(done["gan"]) < 3  # really interrupted
    r = subprocess.run(_train_cmd(path, tmp_path / "killed", "--resume"), env=env, capture_output=True,
                       text=True)
    assert r.returncode == 0, r.stderr
    _, err = straight.communicate(timeout=120)
    assert straight.returncode == 0, err
    a, b = _weights(tmp_path / "straight"), _weights(tmp_path / "killed")
    for part in a:
        assert a[part].keys() == b[part].keys()
        for k in a[part]:
            assert torch.equal(a[part][k], b[part][k]), (part, k)


@pytest.mark.slow
def test_ddp_with_two_gloo_processes_matches_one_process(tiny_dataset, tmp_path):
    import json
    cfg = _cfg(tiny_dataset)
    path = tmp_path / "cfg.json"
    path.write_text(json.dumps(cfg.to_dict()))
    env = dict(os.environ, OMP_NUM_THREADS="1")
    # the one-process run goes on beside the two (one thread each)
    single = subprocess.Popen(_train_cmd(path, tmp_path / "one"), env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    torchrun = [sys.executable, "-m", "torch.distributed.run", "--nproc_per_node", "2",
                "--master_port", "29517", "-m", "terrasketch", "train", str(path),
                "-o", str(tmp_path / "two"), "--quiet"]
    r = subprocess.run(torchrun, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    _, err = single.communicate(timeout=300)
    assert single.returncode == 0, err
    for log, keys in (("vae_log.csv", ("total", "val_total")), ("gan_log.csv", ("g_l1", "d_loss"))):
        one = list(csv.DictReader(open(tmp_path / "one" / log)))
        two = list(csv.DictReader(open(tmp_path / "two" / log)))
        assert len(one) == len(two) == 2
        for r1, r2 in zip(one, two):
            for k in keys:
                assert float(r2[k]) == pytest.approx(float(r1[k]), rel=0.05), (log, k)


def test_config_errors_are_clear(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"vae": {"widht": 0.5}}')
    with pytest.raises(TerrasketchError, match="unknown 'vae' key"):
        load_config(str(bad))
    with pytest.raises(TerrasketchError, match="no such config"):
        load_config("nonexistent-config")


def test_bf16_autocast_trains(tiny_dataset, tmp_path):
    cfg = _cfg(tiny_dataset)
    cfg.bf16 = True
    cfg.vae.epochs = cfg.gan.epochs = 1
    history = run(cfg, tmp_path / "bf16", progress=False)
    assert all(torch.isfinite(torch.tensor(v)) for v in history["gan"][0].values())
    assert (tmp_path / "bf16" / "model" / "generator" / "model.safetensors").exists()


def test_resume_may_retune_only_stages_not_started(tiny_dataset, tmp_path):
    cfg = _cfg(tiny_dataset)
    run(cfg, tmp_path / "r", progress=False, stop_after=("vae", 2))
    retuned = _cfg(tiny_dataset)
    retuned.gan.adv_weight = 0.5          # stage 2 has not started: allowed
    history = run(retuned, tmp_path / "r", resume=True, progress=False)
    assert len(history["gan"]) == 2
    changed = _cfg(tiny_dataset)
    changed.vae.gamma = 0.1               # stage 1 has been trained: refused
    with pytest.raises(TerrasketchError, match="vae differ"):
        run(changed, tmp_path / "r", resume=True, progress=False)


@pytest.mark.slow
def test_device_option_cpu_path_and_a_missing_gpu(tiny_dataset, tmp_path):
    from terrasketch.train.loop import resolve_device
    assert resolve_device("cpu").type == "cpu" and resolve_device("auto").type in ("cpu", "cuda")
    cfg = _cfg(tiny_dataset)
    cfg.vae.epochs = cfg.gan.epochs = 1
    history = run(cfg, tmp_path / "cpu", progress=False, device="auto" if not torch.cuda.is_available() else "cpu")
    assert len(history["gan"]) == 1
    if torch.cuda.is_available():
        pytest.skip("this machine has a GPU: the missing-GPU message cannot be shown")
    r = subprocess.run(_train_cmd("tiny", tmp_path / "gpu", "--device", "cuda", "--dataset", tiny_dataset),
                       capture_output=True, text=True)
    assert r.returncode == 2 and "no CUDA GPU" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_stage2_exports_its_best_validation_epoch(tiny_spatial):
    import json

    import numpy as np

    from terrasketch.kinds import get_kind
    from terrasketch.train.loop import selected_epoch
    run_dir, pipe = tiny_spatial
    rows = list(csv.DictReader(open(run_dir / "gan_log.csv")))
    best = int(np.argmin([float(r["val_l1"]) for r in rows])) + 1
    info = json.loads((run_dir / "model" / "pipeline.json").read_text())
    assert info["selected"] == {"gan": {"epoch": best, "by": "val_l1"}}
    kind = get_kind("spatial")
    assert selected_epoch(kind, "gan", [{"val_l1": 0.3}, {"val_l1": 0.1}, {"val_l1": 0.2}]) == 2
    assert selected_epoch(kind, "vae", [{"val_total": 3}, {"val_total": 4}]) == 2   # not selected: last
    # the guide's rule it was trained with travels in its folder (tiny-spatial: "map", a ground)
    trained = json.loads((run_dir / "model" / "generator" / "config.json").read_text())["config"]
    assert (trained["far_end"], trained["ground_reach"], trained["ground_cap"]) == ("map", 16.0, 12.0)
    g = pipe.runtime.guide
    assert (g.far_end, g.ground_reach, g.ground_cap) == ("map", 16.0, 12.0)
    exported = load_file(run_dir / "model" / "generator" / "model.safetensors")
    last = load_state(run_dir)["models"]["g_ema"]
    same = all(torch.equal(exported[k], last[k]) for k in exported)
    assert same == (best == len(rows))


@pytest.mark.slow
def test_stage1_from_a_model_folder_retrains_only_stage2_exactly(tiny_spatial, tiny_dataset, tmp_path):
    src, _ = tiny_spatial
    # a stage 1 of another architecture (checked below), asked beside the run
    wrong = subprocess.Popen(_train_cmd("spatial-128", tmp_path / "wrong", "--stage1-from", src / "model"),
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    r = subprocess.run(_train_cmd("tiny-spatial", tmp_path / "again", "--dataset", tiny_dataset,
                                  "--stage1-from", src / "model"), capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    new, old = load_state(tmp_path / "again"), load_state(src)
    assert len(new["history"]["vae"]) == 2 and len(new["history"]["gan"]) == 2
    for net in ("vae", "g_ema", "d"):   # stage 1 as given; stage 2 as the uninterrupted run trained it
        assert all(torch.equal(new["models"][net][k], old["models"][net][k]) for k in old["models"][net])
    assert (tmp_path / "again" / "vae_log.csv").exists()
    # a stage 1 of another architecture: one line, nothing written
    _, err = wrong.communicate(timeout=120)
    assert wrong.returncode == 2 and "does not match" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "wrong" / "checkpoint.pt").exists()
