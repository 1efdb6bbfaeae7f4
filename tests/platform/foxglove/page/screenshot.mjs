// Takes a screenshot of a page in headless Chromium, over the DevTools protocol (`chromium
// --screenshot` cannot wait in real time for a page a WebSocket feeds): the first time the page
// says it is ready (document.body.dataset.ready === "yes", and window.holdWhenReady set by this
// script keeps it so) after SETTLE_S seconds, or when WAIT_S
// seconds have passed. The page is laid out at WIDTH x HEIGHT and the picture scaled by SCALE.
//
//   node --experimental-websocket screenshot.mjs URL OUT.png WIDTH HEIGHT SCALE SETTLE_S WAIT_S
//
// Exit 0 when the page got ready, 1 when it did not (the screenshot is written anyway), 2 on bad
// usage or when Chromium does not start.
import { spawn } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

const [url, out, width, height, scale, settleS, waitS] = process.argv.slice(2);
if (waitS === undefined) {
  process.stderr.write("usage: node --experimental-websocket screenshot.mjs URL OUT.png WIDTH HEIGHT SCALE SETTLE_S WAIT_S\n");
  process.exit(2);
}
const profile = mkdtempSync(join(tmpdir(), "live-view-chromium-"));
const chromium = spawn(process.env.CHROMIUM || "chromium",
                       ["--headless=new", "--no-sandbox", "--disable-gpu", "--remote-debugging-address=127.0.0.1",
                        "--remote-debugging-port=0", `--user-data-dir=${profile}`, `--window-size=${width},${height}`,
                        "about:blank"], { stdio: ["ignore", "ignore", "pipe"] });
// Stops Chromium, then removes its profile once it has exited (or after 5 s; its helper processes
// may still write for a moment, hence a second try).
const removeProfile = () => {
  try {
    rmSync(profile, { recursive: true, force: true });
    return true;
  } catch {
    return false;
  }
};
const finish = (code) => {
  const done = () => {
    if (removeProfile()) process.exit(code);
    setTimeout(() => process.exit(removeProfile() ? code : code || 1), 1000);
  };
  if (chromium.exitCode !== null || chromium.signalCode !== null) done();
  chromium.on("exit", done);
  chromium.kill();
  setTimeout(done, 5000).unref();
};
setTimeout(() => { process.stderr.write("screenshot.mjs: Chromium did not answer\n"); finish(2); }, 1000 * (Number(waitS) + 30)).unref();
chromium.on("error", (e) => { process.stderr.write(`screenshot.mjs: cannot start Chromium: ${e.message}\n`); finish(2); });

let stderr = "", driving = false;
chromium.stderr.on("data", (chunk) => {
  if (driving) return;
  stderr += chunk;
  const found = stderr.match(/DevTools listening on (ws:\/\/\S+)/);
  if (found === null) return;
  driving = true;
  drive(found[1]).catch((e) => { process.stderr.write(`screenshot.mjs: ${e.message}\n`); finish(2); });
});

async function drive(browserUrl) {
  const ws = new WebSocket(browserUrl);
  let nextId = 1;
  const pending = new Map();
  ws.onmessage = (event) => {
    const message = JSON.parse(event.data);
    const p = pending.get(message.id);
    if (p === undefined) return;
    pending.delete(message.id);
    message.error ? p.reject(new Error(message.error.message)) : p.resolve(message.result);
  };
  await new Promise((resolve) => (ws.onopen = resolve));
  const send = (method, params = {}, sessionId) =>
    new Promise((resolve, reject) => {
      const id = nextId++;
      pending.set(id, { resolve, reject });
      ws.send(JSON.stringify({ id, method, params, ...(sessionId ? { sessionId } : {}) }));
    });
  const { targetId } = await send("Target.createTarget", { url: "about:blank" });
  const { sessionId } = await send("Target.attachToTarget", { targetId, flatten: true });
  const page = (method, params) => send(method, params, sessionId);
  await page("Emulation.setDeviceMetricsOverride",
             { width: Number(width), height: Number(height), deviceScaleFactor: 1, mobile: false });
  await page("Page.navigate", { url });
  const settled = Date.now() + 1000 * Number(settleS), deadline = Date.now() + 1000 * Number(waitS);
  let ready = false;
  while (!ready && Date.now() < deadline) {
    await new Promise((resolve) => setTimeout(resolve, 250));
    if (Date.now() < settled) continue;
    // From now on the page stops redrawing once it is ready, so the picture is what it said.
    const expression = "window.holdWhenReady = true; document.body && document.body.dataset.ready";
    const { result } = await page("Runtime.evaluate", { expression });
    ready = result.value === "yes";
  }
  const clip = { x: 0, y: 0, width: Number(width), height: Number(height), scale: Number(scale) };
  const { data } = await page("Page.captureScreenshot", { format: "png", clip });
  writeFileSync(out, Buffer.from(data, "base64"));
  process.stdout.write(`${out}: ${ready ? "the page was ready" : `the page was not ready after ${waitS} s`}\n`);
  ws.close();
  finish(ready ? 0 : 1);
}
