#!/usr/bin/env bash
# Rebuild the app's vendored three.js bundle and Swagger UI files from the npm registry, reproducibly:
# `npm ci` installs exactly what package-lock.json pins, then esbuild bundles it.
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
npm run build
sha256sum ../src/terrasketch/app/static/vendor/three.bundle.js ../src/terrasketch/app/static/vendor/swagger-ui/*
