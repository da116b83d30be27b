// The replay viewer in a real headless browser (Debian's chromium, driven by
// playwright-core): makes a replay with the suite's own `pitchlab`, turns it into a page
// with `pitchlab view`, and checks what the page shows against `pitchlab replay --jsonl`:
// the final score and clock, a jump to the first goal, playback, and a screenshot that
// shows the field. Also loads the same page through `pitchlab view --serve`.
//
//   node viewer_test.mjs --pitchlab BUILD/pitchlab --out DIR [--chromium /usr/bin/chromium]
//
// Prints "N passed, N failed" and exits non-zero on any failure, including a missing
// browser or missing node_modules (it says how to install them; it never skips).
import { spawn, spawnSync } from "node:child_process";
import fs from "node:fs";
import { createRequire } from "node:module";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";
import { decodePng } from "./png.mjs";

const here = path.dirname(fileURLToPath(import.meta.url));
const INSTALL_HINT =
  "install with (as root): bash .ci/install-deps.sh (Debian packages chromium, nodejs, npm, " +
  "then `npm ci` in tests/viewer), or by hand: apt-get install chromium && " +
  "(cd tests/viewer && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci)";

function die(message) {
  console.error("viewer_test: FAIL: " + message);
  console.log("0 passed, 1 failed");
  process.exit(1);
}

function args() {
  const a = { chromium: "/usr/bin/chromium" };
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, "");
    if (!["pitchlab", "out", "chromium"].includes(key) || argv[i + 1] === undefined) {
      die("usage: node viewer_test.mjs --pitchlab FILE --out DIR [--chromium FILE]; got " +
          JSON.stringify(argv));
    }
    a[key] = argv[i + 1];
  }
  if (!a.pitchlab || !a.out) die("--pitchlab and --out are required");
  return a;
}

const opts = args();
if (!fs.existsSync(opts.pitchlab)) {
  die("the pitchlab binary " + opts.pitchlab + " does not exist: build it first " +
      "(cmake --build --preset release)");
}
if (!fs.existsSync(opts.chromium)) {
  die("chromium not found at " + opts.chromium + "; " + INSTALL_HINT);
}
let chromium;
try {
  const require = createRequire(path.join(here, "package.json"));
  ({ chromium } = require("playwright-core"));
} catch (err) {
  die("playwright-core is not installed in " + path.join(here, "node_modules") + " (" +
      err.code + "); " + INSTALL_HINT);
}
fs.mkdirSync(opts.out, { recursive: true });

// ---- a replay made by the suite, and what the replay itself says ---------------------
function pitchlab(argv) {
  const r = spawnSync(opts.pitchlab, argv, { encoding: "utf8", maxBuffer: 256 << 20 });
  if (r.status !== 0) {
    die("pitchlab " + argv.join(" ") + " exited " + r.status + ": " + r.stderr + r.stdout);
  }
  return r.stdout;
}

// A seed in which a goal happens; seed 3 does at the time of writing, and the next
// seeds are tried so a change in the strategies does not break the test.
let replayFile, lines;
for (let seed = 3; seed < 23 && !replayFile; ++seed) {
  const file = path.join(opts.out, "viewer_test_seed" + seed + ".pitchreplay");
  pitchlab(["match", "--home", "principle", "--away", "simurosot_default", "--minutes",
            "0.5", "--seed", String(seed), "--replay", file]);
  const jsonl = pitchlab(["replay", file, "--jsonl", "-"]).trim().split("\n").map((l) => JSON.parse(l));
  const ticks = jsonl.slice(1);
  const last = ticks[ticks.length - 1];
  if (last.score[0] + last.score[1] > 0) {
    replayFile = file;
    lines = jsonl;
  }
}
if (!replayFile) die("no seed in 3..22 gave a goal in 30 s of principle vs simurosot_default");
const header = lines[0];
const ticks = lines.slice(1);
const last = ticks[ticks.length - 1];
const firstGoal = ticks.findIndex((t) => t.call === "goal");
if (firstGoal < 0) die("the final score is not 0-0 but no tick has a goal call");
const goalTick = ticks[firstGoal];

// The clock as the page shows it (min:ss.cc, truncated to hundredths).
function clockText(t) {
  const cs = Math.floor(t * 100 + 1e-6);
  return Math.floor(cs / 6000) + ":" + ((cs % 6000) / 100).toFixed(2).padStart(5, "0");
}

// ---- checks ------------------------------------------------------------------------
let passed = 0, failed = 0;
function check(name, ok, detail) {
  if (ok) {
    ++passed;
    console.log("ok   " + name);
  } else {
    ++failed;
    console.log("FAIL " + name + (detail === undefined ? "" : ": " + detail));
  }
}
const shown = async (page) => ({
  home: await page.textContent("#score-home"),
  away: await page.textContent("#score-away"),
  clock: await page.textContent("#clock"),
  readout: await page.textContent("#tick-readout"),
});

const htmlFile = path.join(opts.out, "viewer_test.html");
const printed = pitchlab(["view", replayFile, "--out", htmlFile]).trim();
check("view prints the page's path", printed === htmlFile, printed);

const browser = await chromium.launch({
  executablePath: opts.chromium,
  headless: true,
  // As root chromium needs --no-sandbox; the page is our own file.
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 860 } });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  // The page must need nothing from anywhere: any request but the page itself fails it.
  const requests = [];
  page.on("request", (r) => requests.push(r.url()));
  await page.goto(pathToFileURL(htmlFile).href);
  await page.waitForFunction(() => window.pitchlabViewer && window.pitchlabViewer.ready,
                             null, { timeout: 10000 });
  check("no script errors", errors.length === 0, errors.join("; "));
  check("the page loads nothing else", requests.length === 1, requests.join(", "));
  check("team names shown",
        (await page.textContent("#home-name")) === header.home.name &&
            (await page.textContent("#away-name")) === header.away.name);

  // At the start: 0-0 and the first tick's clock.
  let s = await shown(page);
  check("start score 0-0", s.home === "0" && s.away === "0", JSON.stringify(s));
  check("start clock", s.clock === clockText(ticks[0].time), s.clock);

  // End (key End): the final score and clock of the replay.
  await page.keyboard.press("End");
  s = await shown(page);
  check("final score matches the replay",
        s.home === String(last.score[0]) && s.away === String(last.score[1]),
        JSON.stringify(s) + " vs " + JSON.stringify(last.score));
  check("final clock matches the replay", s.clock === clockText(last.time),
        s.clock + " vs " + clockText(last.time));
  check("tick readout at the end", s.readout === "tick " + last.tick + " / " + last.tick,
        s.readout);

  // Back to the start, then the "next goal" button: the shown score gains the goal.
  await page.click("#btn-start");
  await page.click("#btn-next-goal");
  s = await shown(page);
  const scorer = goalTick.call_team;
  const expected = [goalTick.score[0], goalTick.score[1]];
  expected[scorer] += 1;
  check("next goal lands on the goal's tick", s.clock === clockText(goalTick.time) &&
        s.readout.startsWith("tick " + goalTick.tick + " "), JSON.stringify(s));
  check("the shown score counts the goal",
        s.home === String(expected[0]) && s.away === String(expected[1]),
        JSON.stringify(s) + " vs " + JSON.stringify(expected));
  check("the score after the goal matches the next recorded tick",
        firstGoal + 1 >= ticks.length ||
            (ticks[firstGoal + 1].score[0] === expected[0] &&
             ticks[firstGoal + 1].score[1] === expected[1]));
  const banner = await page.textContent("#call-banner");
  check("the goal is announced", /GOAL/.test(banner), banner);
  // With its restart (replay version 3): a kick-off for the conceding team.
  const conceder = goalTick.restart_team === 0 ? "home" : "away";
  check("the goal's restart is shown", banner.includes("kick off for " + conceder),
        banner + " vs " + JSON.stringify(goalTick));
  // One tick back (arrow key) is before the goal: the score drops back.
  await page.keyboard.press("ArrowLeft");
  s = await shown(page);
  check("one tick before the goal the score is the recorded one",
        s.home === String(goalTick.score[0]) && s.away === String(goalTick.score[1]),
        JSON.stringify(s));
  const roles = await page.$$eval("#home-panel tbody td:nth-child(2)", (tds) =>
      tds.map((td) => td.textContent.replace(/ /g, "_")));
  const expectedRoles = ticks[firstGoal - 1].roles.home;
  check("home roles shown match the replay", JSON.stringify(roles) === JSON.stringify(expectedRoles),
        JSON.stringify(roles) + " vs " + JSON.stringify(expectedRoles));

  // Playback at 8x for half a second moves the clock forward.
  await page.click("#btn-start");
  await page.selectOption("#speed", "8");
  await page.click("#btn-play");
  await page.waitForTimeout(500);
  await page.click("#btn-play");
  const played = await page.evaluate(() => window.pitchlabViewer.state());
  check("playback at 8x advances (at least 60 ticks in 0.5 s)", played.index >= 60 && !played.playing,
        JSON.stringify(played));

  // A screenshot of the field at the goal, saved to the build dir and checked: most
  // of the canvas is grass green, and the halfway line is a white column through it.
  await page.click("#btn-start");
  await page.click("#btn-next-goal");
  const shotFile = path.join(opts.out, "viewer_test.png");
  const canvas = await page.$("#field");
  const box = await canvas.boundingBox();
  await page.screenshot({ path: shotFile, fullPage: true });
  const png = decodePng(fs.readFileSync(shotFile));
  const px = (x, y) => {
    const k = (Math.round(y) * png.width + Math.round(x)) * 4;
    return [png.data[k], png.data[k + 1], png.data[k + 2]];
  };
  const green = ([r, g, b]) => g > 90 && g > r + 40 && g > b + 40;
  const white = ([r, g, b]) => r > 220 && g > 220 && b > 220;
  let greenCount = 0, total = 0;
  for (let y = box.y; y < box.y + box.height; y += 2) {
    for (let x = box.x; x < box.x + box.width; x += 2) {
      ++total;
      if (green(px(x, y))) ++greenCount;
    }
  }
  check("the screenshot shows a green field (> 60 % of the canvas)",
        greenCount / total > 0.6, (100 * greenCount / total).toFixed(1) + " %");
  // The halfway line: in the rows of the field, a white pixel within 2 px of the
  // centre column (robots may hide a few rows).
  const centreX = box.x + box.width / 2;
  let lineRows = 0, rows = 0;
  for (let y = box.y + box.height * 0.1; y < box.y + box.height * 0.9; y += 1) {
    ++rows;
    for (let dx = -2; dx <= 2; ++dx) {
      if (white(px(centreX + dx, y))) {
        ++lineRows;
        break;
      }
    }
  }
  check("the screenshot shows the halfway line (> 70 % of the rows)", lineRows / rows > 0.7,
        (100 * lineRows / rows).toFixed(1) + " %");
  // Beside the line, grass: the white is a line, not a white page. Five points a side,
  // most of them green (a robot or the ball may stand on one or two).
  const greenBeside = (side) => {
    let n = 0;
    for (const f of [0.2, 0.3, 0.4, 0.6, 0.7]) {
      if (green(px(centreX + side * 0.1 * box.width, box.y + f * box.height))) ++n;
    }
    return n;
  };
  check("grass on both sides of the halfway line",
        greenBeside(-1) >= 3 && greenBeside(1) >= 3,
        greenBeside(-1) + " and " + greenBeside(1) + " of 5 points green");
  console.log("screenshot: " + shotFile);

  // "copy link" gives the address of the moment shown: "#tick=N".
  await page.click("#btn-link");
  const copied = await page.inputValue("#link-readout");
  check("copy link names the shown tick",
        copied === pathToFileURL(htmlFile).href + "#tick=" + goalTick.tick, copied);
  await page.close();

  // A link to a moment opens there: #tick=N, #t=SECONDS and ?tick=N (a shared link, a
  // headless screenshot of a goal).
  const opened = async (suffix) => {
    const p = await browser.newPage({ viewport: { width: 1280, height: 860 } });
    await p.goto(pathToFileURL(htmlFile).href + suffix);
    await p.waitForFunction(() => window.pitchlabViewer && window.pitchlabViewer.ready,
                            null, { timeout: 10000 });
    const r = await shown(p);
    await p.close();
    return r;
  };
  s = await opened("#tick=" + goalTick.tick);
  check("#tick=N opens at that tick",
        s.readout.startsWith("tick " + goalTick.tick + " ") &&
            s.home === String(expected[0]) && s.away === String(expected[1]),
        JSON.stringify(s));
  s = await opened("#t=" + goalTick.time);
  check("#t=SECONDS opens at that moment", s.clock === clockText(goalTick.time),
        JSON.stringify(s));
  s = await opened("?tick=" + goalTick.tick);
  check("?tick=N opens at that tick", s.readout.startsWith("tick " + goalTick.tick + " "),
        JSON.stringify(s));

  // The same page served by `pitchlab view --serve` on a free localhost port.
  const server = spawn(opts.pitchlab, ["view", replayFile, "--serve", "--port", "0"],
                       { stdio: ["ignore", "pipe", "pipe"] });
  try {
    const url = await new Promise((resolve, reject) => {
      let out = "";
      const timer = setTimeout(() => reject(new Error("no URL printed within 10 s")), 10000);
      server.stdout.on("data", (d) => {
        out += d;
        const m = out.match(/^(http:\/\/127\.0\.0\.1:\d+\/)$/m);
        if (m) {
          clearTimeout(timer);
          resolve(m[1]);
        }
      });
      server.on("exit", (code) => reject(new Error("view --serve exited " + code)));
    });
    const served = await browser.newPage();
    await served.goto(url);
    await served.waitForFunction(() => window.pitchlabViewer && window.pitchlabViewer.ready,
                                 null, { timeout: 10000 });
    await served.keyboard.press("End");
    s = await shown(served);
    check("served page shows the final score",
          s.home === String(last.score[0]) && s.away === String(last.score[1]), JSON.stringify(s));
  } catch (err) {
    check("serve mode", false, String(err));
  } finally {
    server.kill("SIGTERM");
  }
} finally {
  await browser.close();
}
console.log(passed + " passed, " + failed + " failed");
process.exit(failed === 0 ? 0 : 1);
