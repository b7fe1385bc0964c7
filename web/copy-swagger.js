// Copies the Swagger UI files that the app's /docs page loads (no CDN: it works offline).
const fs = require("fs");
const path = require("path");
const src = path.join(__dirname, "node_modules", "swagger-ui-dist");
const dst = path.join(__dirname, "..", "src", "terrasketch", "app", "static", "vendor", "swagger-ui");
fs.mkdirSync(dst, { recursive: true });
for (const name of ["swagger-ui-bundle.js", "swagger-ui.css", "favicon-32x32.png", "LICENSE"]) {
  fs.copyFileSync(path.join(src, name), path.join(dst, name));
}
