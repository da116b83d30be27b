// The pitchlab replay viewer: draws the field from the replay's geometry and plays the
// recorded ticks on a canvas. The replay is the JSON in <script id="replay-data">,
// written by experiments/viewer/viewer_page.cc (its header documents every key). World
// frame: metres, origin at the field centre, x along the length, y up, headings in rad
// counter-clockwise from +x.
"use strict";
(function () {
  const HOME = 0, AWAY = 1, ROBOTS = 5;
  const COLOURS = {
    team: ["#2f6fdf", "#f2c230"],  // FIRA blue and yellow patches (see viewer.css)
    teamText: ["#ffffff", "#1d2127"],
    grass: "#2e7d32",
    grassDark: "#2a7330",
    line: "#ffffff",
    wall: "#5d4037",
    ball: "#ff8a00",
  };
  const TRAIL_TICKS = 30;        // ball trail length (ticks; half a second at 60 Hz)
  const BANNER_SECONDS = 2.0;    // a call stays announced this long (match time)
  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8];
  const $ = (id) => document.getElementById(id);

  function fail(message) {
    const e = $("error");
    e.hidden = false;
    e.textContent = message;
    window.pitchlabViewer = { ready: false, error: message };
  }

  let data;
  try {
    data = JSON.parse($("replay-data").textContent);
  } catch (err) {
    fail("No replay in this page: open a page written by 'pitchlab view REPLAY'.");
    return;
  }
  if (!data || data.format !== "pitchlab-viewer" || data.version !== 1) {
    fail("This page's replay data is not pitchlab-viewer version 1.");
    return;
  }
  const n = data.n;
  const teams = [data.home, data.away];
  const F = data.field;

  // ---- derived per-tick facts and the event list -------------------------------------
  // The recorded score is the score before the tick's call; the page shows the score
  // after it, so the goal's own tick already counts it.
  const goalCall = data.calls.indexOf("goal");
  const callAt = new Map(data.events.map((e) => [e[0], e]));
  function shownScore(i) {
    const s = [data.score[2 * i], data.score[2 * i + 1]];
    const e = callAt.get(i);
    if (e && e[1] === goalCall && (e[2] === HOME || e[2] === AWAY)) s[e[2]] += 1;
    return s;
  }
  const pretty = (name) => name.replace(/_/g, " ");
  const teamWord = (t) => (t === HOME ? "home" : t === AWAY ? "away" : "");

  function callText(e) {
    const call = data.calls[e[1]];
    const team = e[2] === HOME || e[2] === AWAY ? teams[e[2]].name + " (" + teamWord(e[2]) + ")" : "";
    const foul = e[3] > 0 ? pretty(data.fouls[e[3]]) : "";
    switch (call) {
      case "goal": return "GOAL " + team;
      case "disallowed_goal": return "goal disallowed: " + team + (foul ? ", " + foul : "");
      case "foul": return "foul by " + team + (foul ? ": " + foul : "");
      case "goal_area_stalemate": return "stalemate in the goal area of " + team;
      default: return pretty(call) + (team ? " " + team : "");
    }
  }

  // kind: "goal" (the shown score changed), "foul" (foul or disallowed goal), "restart"
  // (the game state left play), "call" (any other call: stalemates, half and full time).
  const events = [];
  let previous = [0, 0];
  for (let i = 0; i < n; ++i) {
    const s = shownScore(i);
    const e = callAt.get(i);
    if (s[0] !== previous[0] || s[1] !== previous[1]) {
      const text = e && e[1] === goalCall ? callText(e) : "score changed";
      events.push({ i, kind: "goal", text: text + ", " + s[0] + "\u2013" + s[1] });
    } else if (e) {
      const call = data.calls[e[1]];
      const kind = call === "foul" || call === "disallowed_goal" ? "foul" : "call";
      events.push({ i, kind, text: callText(e) });
    }
    const st = data.states[data.state[i]];
    if (i > 0 && data.state[i] !== data.state[i - 1] && st !== "play") {
      events.push({ i, kind: "restart", text: pretty(st) });
    }
    previous = s;
  }

  // ---- the canvas: world <-> pixels --------------------------------------------------
  const canvas = $("field");
  const ctx = canvas.getContext("2d");
  const margin = 0.06;  // world margin around the walls (m)
  const extentX = F.length / 2 + Math.max(F.goal_depth, 0) + margin;
  const extentY = F.width / 2 + margin;
  let scale = 1, cx = 0, cy = 0;  // pixels per metre; canvas centre (pixels)

  function resize() {
    const ratio = window.devicePixelRatio || 1;
    const cssWidth = Math.max(200, canvas.parentElement.clientWidth);
    const cssHeight = cssWidth * extentY / extentX;
    canvas.style.height = cssHeight + "px";
    canvas.width = Math.round(cssWidth * ratio);
    canvas.height = Math.round(cssHeight * ratio);
    scale = canvas.width / (2 * extentX);
    cx = canvas.width / 2;
    cy = canvas.height / 2;
    draw();
  }
  const px = (x) => cx + x * scale;
  const py = (y) => cy - y * scale;  // world y is up, canvas y is down

  function rect(x0, y0, x1, y1) {
    ctx.beginPath();
    ctx.rect(px(Math.min(x0, x1)), py(Math.max(y0, y1)), Math.abs(x1 - x0) * scale,
             Math.abs(y1 - y0) * scale);
  }

  // Which team defends the goal at x = sign * length / 2 in `half`: the home team
  // attacks +x in the first half, and the sides change at half time.
  const defenderOf = (sign, half) => ((sign < 0) === (half === 0) ? HOME : AWAY);

  function drawField(half) {
    const hl = F.length / 2, hw = F.width / 2;
    ctx.fillStyle = "#14351c";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    // Walls, then the grass inside them with mowing stripes.
    const wall = F.wall_thickness;
    ctx.fillStyle = COLOURS.wall;
    rect(-hl - wall, -hw - wall, hl + wall, hw + wall);
    ctx.fill();
    ctx.fillStyle = COLOURS.grass;
    rect(-hl, -hw, hl, hw);
    ctx.fill();
    ctx.fillStyle = COLOURS.grassDark;
    const stripes = 10;
    for (let k = 0; k < stripes; k += 2) {
      rect(-hl + k * F.length / stripes, -hw, -hl + (k + 1) * F.length / stripes, hw);
      ctx.fill();
    }
    // Goals: the box behind each goal line, tinted with its defender's colour.
    for (const sign of [-1, 1]) {
      const gx = sign * hl;
      ctx.fillStyle = COLOURS.grass;
      rect(gx, -F.goal_width / 2, gx + sign * F.goal_depth, F.goal_width / 2);
      ctx.fill();
      ctx.globalAlpha = 0.45;
      ctx.fillStyle = COLOURS.team[defenderOf(sign, half)];
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.strokeStyle = COLOURS.wall;
      ctx.lineWidth = Math.max(2, wall * scale);
      ctx.beginPath();
      ctx.moveTo(px(gx), py(F.goal_width / 2));
      ctx.lineTo(px(gx + sign * F.goal_depth), py(F.goal_width / 2));
      ctx.lineTo(px(gx + sign * F.goal_depth), py(-F.goal_width / 2));
      ctx.lineTo(px(gx), py(-F.goal_width / 2));
      ctx.stroke();
    }
    // Lines: 1 cm wide, at least 1.5 px.
    ctx.strokeStyle = COLOURS.line;
    ctx.fillStyle = COLOURS.line;
    ctx.lineWidth = Math.max(1.5, 0.01 * scale);
    rect(-hl, -hw, hl, hw);
    ctx.stroke();
    ctx.beginPath();
    ctx.moveTo(px(0), py(hw));
    ctx.lineTo(px(0), py(-hw));
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(px(0), py(0), F.centre_circle_radius * scale, 0, 2 * Math.PI);
    ctx.stroke();
    spot(0, 0);
    for (const sign of [-1, 1]) {
      const gx = sign * hl;
      rect(gx, -F.penalty_area_width / 2, gx - sign * F.penalty_area_depth, F.penalty_area_width / 2);
      ctx.stroke();
      rect(gx, -F.goal_area_width / 2, gx - sign * F.goal_area_depth, F.goal_area_width / 2);
      ctx.stroke();
      spot(gx - sign * F.penalty_spot_distance, 0);
      for (const ys of [-1, 1]) {
        cross(gx - sign * F.free_ball_spot_from_goal_line, ys * (hw - F.free_ball_spot_from_side_wall));
      }
    }
    // Solid corner triangles (part of the wall).
    ctx.fillStyle = COLOURS.wall;
    const c = F.corner_triangle;
    for (const sx of [-1, 1]) {
      for (const sy of [-1, 1]) {
        ctx.beginPath();
        ctx.moveTo(px(sx * hl), py(sy * hw));
        ctx.lineTo(px(sx * (hl - c)), py(sy * hw));
        ctx.lineTo(px(sx * hl), py(sy * (hw - c)));
        ctx.closePath();
        ctx.fill();
      }
    }
  }
  function spot(x, y) {
    ctx.beginPath();
    ctx.arc(px(x), py(y), Math.max(2, 0.008 * scale), 0, 2 * Math.PI);
    ctx.fill();
  }
  function cross(x, y) {
    const a = 0.015 * scale;
    ctx.beginPath();
    ctx.moveTo(px(x) - a, py(y));
    ctx.lineTo(px(x) + a, py(y));
    ctx.moveTo(px(x), py(y) - a);
    ctx.lineTo(px(x), py(y) + a);
    ctx.stroke();
  }

  function roleName(team, index) {
    if (index < 0) return "";
    const names = teams[team].roles;
    return index < names.length ? names[index] : "#" + index;
  }
  function modeName(team, index) {
    if (index < 0) return "";
    const names = teams[team].modes;
    return index < names.length ? names[index] : "#" + index;
  }

  function drawBall(i) {
    // The trail stops at a jump (a restart placing the ball), so it never draws a line
    // across the field.
    ctx.lineCap = "round";
    ctx.lineWidth = Math.max(2, data.ball_radius * scale);
    for (let k = i; k > Math.max(0, i - TRAIL_TICKS); --k) {
      const x0 = data.ball[2 * k - 2], y0 = data.ball[2 * k - 1];
      const x1 = data.ball[2 * k], y1 = data.ball[2 * k + 1];
      if (Math.hypot(x1 - x0, y1 - y0) > 0.15) break;
      ctx.globalAlpha = 0.6 * (1 - (i - k) / TRAIL_TICKS);
      ctx.strokeStyle = COLOURS.ball;
      ctx.beginPath();
      ctx.moveTo(px(x0), py(y0));
      ctx.lineTo(px(x1), py(y1));
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
    ctx.lineCap = "butt";
    ctx.fillStyle = COLOURS.ball;
    ctx.strokeStyle = "#7a3e00";
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.arc(px(data.ball[2 * i]), py(data.ball[2 * i + 1]),
            Math.max(3, data.ball_radius * scale), 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }

  function drawRobots(i, showRoles) {
    const half = data.robot_size * scale / 2;
    const fontPx = Math.max(9, Math.round(half * 1.1));
    for (let team = 0; team < 2; ++team) {
      for (let r = 0; r < ROBOTS; ++r) {
        const k = 30 * i + 3 * (ROBOTS * team + r);
        const x = px(data.robots[k]), y = py(data.robots[k + 1]), h = data.robots[k + 2];
        ctx.save();
        ctx.translate(x, y);
        ctx.rotate(-h);  // canvas angles turn clockwise
        ctx.fillStyle = COLOURS.team[team];
        ctx.strokeStyle = "#111";
        ctx.lineWidth = 1.5;
        ctx.fillRect(-half, -half, 2 * half, 2 * half);
        ctx.strokeRect(-half, -half, 2 * half, 2 * half);
        // The heading: a bar along the front face and a wedge pointing forward.
        ctx.fillStyle = "#111";
        ctx.fillRect(half * 0.55, -half, half * 0.45, 2 * half);
        ctx.beginPath();
        ctx.moveTo(half * 1.45, 0);
        ctx.lineTo(half, -half * 0.4);
        ctx.lineTo(half, half * 0.4);
        ctx.closePath();
        ctx.fill();
        ctx.restore();
        ctx.fillStyle = COLOURS.teamText[team];
        ctx.font = "bold " + fontPx + "px system-ui, sans-serif";
        ctx.textAlign = "center";
        ctx.textBaseline = "middle";
        ctx.fillText(String(r), x, y);
        if (showRoles) {
          const role = roleName(team, data.roles[10 * i + ROBOTS * team + r]);
          if (role) {
            ctx.font = Math.max(9, Math.round(fontPx * 0.8)) + "px system-ui, sans-serif";
            ctx.fillStyle = "rgba(0,0,0,0.55)";
            const w = ctx.measureText(role).width + 6;
            ctx.fillRect(x - w / 2, y + half * 1.5, w, fontPx);
            ctx.fillStyle = "#ffffff";
            ctx.fillText(pretty(role), x, y + half * 1.5 + fontPx / 2);
          }
        }
      }
    }
  }

  // ---- the page state ----------------------------------------------------------------
  let index = 0;        // row shown (0-based)
  let position = 0;     // fractional row while playing
  let playing = false;
  let speed = 1;
  let lastFrame = null;

  function clockText(t) {
    const cs = Math.floor(t * 100 + 1e-6);
    const m = Math.floor(cs / 6000);
    const s = (cs % 6000) / 100;
    return m + ":" + s.toFixed(2).padStart(5, "0");
  }

  const panels = [$("home-panel"), $("away-panel")];
  for (let team = 0; team < 2; ++team) {
    panels[team].querySelector(".name").textContent = teams[team].name;
    const body = panels[team].querySelector("tbody");
    for (let r = 0; r < ROBOTS; ++r) {
      const row = document.createElement("tr");
      row.innerHTML = "<td></td><td></td>";
      row.cells[0].textContent = String(r);
      body.appendChild(row);
    }
  }
  $("home-name").textContent = teams[HOME].name;
  $("away-name").textContent = teams[AWAY].name;
  $("provenance").textContent = "seed " + data.seed + " \u00b7 match hash " + data.match_hash +
      " \u00b7 field " + F.name + " " + F.length + " \u00d7 " + F.width + " m \u00b7 " +
      n + " ticks at " + data.hz + " Hz";
  const scrub = $("scrub");
  scrub.max = String(Math.max(0, n - 1));

  const eventList = $("events");
  const eventItems = events.map((ev) => {
    const li = document.createElement("li");
    li.className = ev.kind;
    li.dataset.index = String(ev.i);
    const b = document.createElement("button");
    b.textContent = clockText(data.time[ev.i]) + " " + ev.text;
    b.addEventListener("click", () => { pause(); seek(ev.i); });
    li.appendChild(b);
    eventList.appendChild(li);
    return li;
  });

  function lastCall(i) {
    // The most recent call within BANNER_SECONDS of match time.
    for (let k = i; k >= 0 && data.time[i] - data.time[k] <= BANNER_SECONDS; --k) {
      const e = callAt.get(k);
      if (e) return e;
    }
    return null;
  }

  function updateText() {
    const i = index;
    const s = shownScore(i);
    $("score-home").textContent = String(s[0]);
    $("score-away").textContent = String(s[1]);
    $("clock").textContent = clockText(data.time[i]);
    $("half").textContent = data.half[i] === 0 ? "1st half" : "2nd half";
    const st = data.states[data.state[i]];
    const gs = $("game-state");
    gs.textContent = st === "place_kick" ? "kick-off" : pretty(st);
    gs.classList.toggle("restart", st !== "play");
    const e = lastCall(i);
    $("call-banner").textContent = e ? callText(e) : "";
    $("tick-readout").textContent = "tick " + data.tick[i] + " / " + data.tick[n - 1];
    scrub.value = String(i);
    for (let team = 0; team < 2; ++team) {
      const mode = modeName(team, data.mode[2 * i + team]);
      panels[team].querySelector(".mode-name").textContent = mode ? pretty(mode) : "\u2014";
      const defendsLeft = defenderOf(-1, data.half[i]) === team;
      panels[team].querySelector(".side").textContent =
          defendsLeft ? "defends the left goal, attacks \u2192" : "\u2190 attacks, defends the right goal";
      const rows = panels[team].querySelector("tbody").rows;
      for (let r = 0; r < ROBOTS; ++r) {
        const role = roleName(team, data.roles[10 * i + ROBOTS * team + r]);
        rows[r].cells[1].textContent = role ? pretty(role) : "\u2014";
      }
    }
    let current = -1;
    for (let k = 0; k < events.length && events[k].i <= i; ++k) current = k;
    eventItems.forEach((li, k) => li.classList.toggle("current", k === current));
    $("btn-play").textContent = playing ? "\u2759\u2759 pause" : "\u25B6 play";
  }

  function draw() {
    if (n === 0) return;
    drawField(data.half[index]);
    drawBall(index);
    drawRobots(index, $("show-roles").checked);
  }

  function seek(i) {
    index = Math.max(0, Math.min(n - 1, Math.round(i)));
    position = index;
    updateText();
    draw();
  }
  function play() {
    if (n === 0) return;
    if (index >= n - 1) seek(0);
    playing = true;
    lastFrame = null;
    updateText();
    requestAnimationFrame(frame);
  }
  function pause() {
    playing = false;
    updateText();
  }
  function frame(now) {
    if (!playing) return;
    if (lastFrame !== null) {
      // At most a quarter second per frame, so a hidden tab does not leap ahead.
      const dt = Math.min(0.25, (now - lastFrame) / 1000);
      position = Math.min(n - 1, position + dt * speed * data.hz);
      const next = Math.floor(position);
      if (next !== index) {
        index = next;
        updateText();
        draw();
      }
      if (index >= n - 1) {
        pause();
        return;
      }
    }
    lastFrame = now;
    requestAnimationFrame(frame);
  }
  function setSpeed(s) {
    speed = s;
    $("speed").value = String(s);
  }
  function jump(kinds, direction) {
    const list = events.filter((ev) => kinds.includes(ev.kind));
    const target = direction > 0 ? list.find((ev) => ev.i > index)
                                 : list.reverse().find((ev) => ev.i < index);
    if (target) {
      pause();
      seek(target.i);
    }
  }
  const nextGoal = () => jump(["goal"], 1), prevGoal = () => jump(["goal"], -1);
  const nextFoul = () => jump(["foul"], 1), prevFoul = () => jump(["foul"], -1);
  const step = (d) => { pause(); seek(index + d); };

  $("btn-play").addEventListener("click", () => (playing ? pause() : play()));
  $("btn-start").addEventListener("click", () => { pause(); seek(0); });
  $("btn-end").addEventListener("click", () => { pause(); seek(n - 1); });
  $("btn-step-back").addEventListener("click", () => step(-1));
  $("btn-step-fwd").addEventListener("click", () => step(1));
  $("btn-next-goal").addEventListener("click", nextGoal);
  $("btn-prev-goal").addEventListener("click", prevGoal);
  $("btn-next-foul").addEventListener("click", nextFoul);
  $("btn-prev-foul").addEventListener("click", prevFoul);
  $("speed").addEventListener("change", (e) => setSpeed(Number(e.target.value)));
  $("show-roles").addEventListener("change", draw);
  scrub.addEventListener("input", () => seek(Number(scrub.value)));

  // Keys work wherever the focus is (the scrub bar and the speed list would otherwise
  // take the arrows for themselves).
  window.addEventListener("keydown", (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    let handled = true;
    switch (e.key) {
      case " ": playing ? pause() : play(); break;
      case "ArrowLeft": step(e.shiftKey ? -Math.round(data.hz) : -1); break;
      case "ArrowRight": step(e.shiftKey ? Math.round(data.hz) : 1); break;
      case "Home": pause(); seek(0); break;
      case "End": pause(); seek(n - 1); break;
      case "g": nextGoal(); break;
      case "G": prevGoal(); break;
      case "f": nextFoul(); break;
      case "F": prevFoul(); break;
      case "+": case "=": setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, SPEEDS.indexOf(speed) + 1)]); break;
      case "-": setSpeed(SPEEDS[Math.max(0, SPEEDS.indexOf(speed) - 1)]); break;
      default: handled = false;
    }
    if (handled) e.preventDefault();
  }, true);
  window.addEventListener("resize", resize);

  if (n === 0) {
    fail("This replay has no ticks.");
    return;
  }
  resize();
  seek(0);

  // For scripts and tests: the state the page shows, and the same actions as the
  // controls.
  window.pitchlabViewer = {
    ready: true,
    ticks: n,
    events: events.map((ev) => ({ index: ev.i, kind: ev.kind, text: ev.text })),
    state: () => ({ index, tick: data.tick[index], time: data.time[index],
                    score: shownScore(index), playing, speed }),
    seek: (i) => { pause(); seek(i); },
    play,
    pause,
  };
})();
