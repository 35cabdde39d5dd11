// Loads rp_view's page in headless Chromium (Debian's /usr/bin/chromium,
// driven by playwright-core) and reports, as one JSON line, what the DOM
// shows over time: the step (#step) sampled every 100 ms, the robots drawn
// (svg circle.robot), their behaviours, and a screenshot saved to --shot.
//
//   node view_check.mjs URL --shot FILE [--seconds S] [--start "COMMAND"] [--click-play] [--seek FRACTION]
//
// --start: a command run (bash -c) once the page has its scene, e.g. the
// experiment a live view watches; sampling then lasts until it exits.
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";

const args = process.argv.slice(2);
const url = args[0];
const opt = (name, dflt) => {
  const i = args.indexOf(name);
  return i < 0 ? dflt : args[i + 1];
};
const shot = opt("--shot", "viewer.png");
const seconds = Number(opt("--seconds", "3"));
const start = opt("--start", "");
const seek = opt("--seek", "");

const browser = await chromium.launch({
  executablePath: process.env.RP_CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"],
});
const result = { steps: [], errors: [] };
// Stopped from outside (a benchmark's page): close the browser, never leave it running.
let stopping = false;
for (const sig of ["SIGTERM", "SIGINT"]) process.on(sig, () => (stopping = true));
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 800 } });
  page.on("pageerror", (e) => result.errors.push(String(e)));
  page.on("console", (m) => { if (m.type() === "error") result.errors.push(m.text()); });
  await page.goto(url);
  await page.waitForSelector("svg#scene rect.workspace", { timeout: 15000 });
  result.mode = await page.textContent("#mode");
  let run = null;
  let runExit = null;
  if (start) {
    run = spawn("bash", ["-c", start], { stdio: "ignore" });
    run.on("exit", (code) => (runExit = code));
  }
  const t0 = Date.now();
  while (!stopping && (run ? runExit === null && Date.now() - t0 < 300000 : Date.now() - t0 < seconds * 1000)) {
    const s = await page.textContent("#step");
    if (/^\d+$/.test(s)) result.steps.push(Number(s));
    await page.waitForTimeout(100);
  }
  result.runExit = runExit;
  await page.waitForTimeout(500);  // the last frames of a live run
  result.finalStep = Number(await page.textContent("#step"));
  result.robots = await page.$$eval("svg#scene circle.robot", (cs) => cs.length);
  result.behaviors = await page.$$eval("svg#scene circle.robot", (cs) => [...new Set(cs.map((c) => c.dataset.behavior))]);
  result.frames = Number(await page.getAttribute("body", "data-frames"));
  result.deviationPoints = await page.$eval("#deviation polyline.devline", (p) => p.points.numberOfItems);
  if (seek) {
    // The slider as a person drags it: pause, then move it. Pausing is a
    // toggle, and a recording that reaches its end stops by itself: a click
    // on a stale "pause" then starts it again from the top (a CI flake), so
    // click until the button says "play" and stays so.
    for (let i = 0; i < 20; i++) {
      if ((await page.textContent("#play")) === "pause") await page.click("#play");
      await page.waitForTimeout(50);
      if ((await page.textContent("#play")) === "play") break;
    }
    await page.$eval("#seek", (s, f) => {
      s.value = Math.round(Number(s.max) * f);
      s.dispatchEvent(new Event("input"));
    }, Number(seek));
    result.seekStep = Number(await page.textContent("#step"));
    await page.waitForTimeout(300);
    result.seekStepLater = Number(await page.textContent("#step"));  // paused: unchanged
  }
  await page.screenshot({ path: shot });
  result.shot = shot;
} catch (e) {
  result.errors.push(String(e));
} finally {
  await browser.close();
}
console.log(JSON.stringify(result));
