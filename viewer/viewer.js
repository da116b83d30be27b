// The pitchlab replay viewer, part 3 of 3 (see viewer_replay.js): reads the replay, the
// JSON in <script id="replay-data"> written by viewer/viewer_page.cc, and
// plays the recorded ticks: the scoreboard, the team panels, the event list, the
// playback controls and keys, and window.pitchlabViewer for scripts. The field is drawn
// by viewer_field.js.
"use strict";
(function () {
  const BANNER_SECONDS = 2.0;  // a call stays announced this long (match time)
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
  if (!data || data.format !== "pitchlab-viewer" || data.version !== 2) {
    fail("This page's replay data is not pitchlab-viewer version 2.");
    return;
  }
  const n = data.n;
  const F = data.field;
  const facts = replayFacts(data);
  const { teams, callAt, shownScore, pretty, callText, events, roleName, modeName,
          defenderOf } = facts;
  const painter = fieldPainter($("field"), data, facts);

  function resize() {
    painter.fit();
    draw();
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
    painter.draw(index, $("show-roles").checked);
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

  // A link to a moment: "#t=74.6" (match time in seconds) or "#tick=N" (the recorded
  // tick number), also as "?t=" / "?tick=" in the query; the first tick at or after it.
  function momentIndex(text) {
    const params = new URLSearchParams(text.replace(/^[#?]/, ""));
    let i = -1;
    if (params.has("tick")) {
      const t = Number(params.get("tick"));
      if (Number.isFinite(t)) i = data.tick.findIndex((k) => k >= t);
    } else if (params.has("t")) {
      const t = Number(params.get("t"));
      if (Number.isFinite(t)) i = data.time.findIndex((k) => k >= t - 1e-9);
    } else {
      return null;
    }
    return i < 0 ? n - 1 : i;
  }
  function startIndex() {
    const fromHash = momentIndex(location.hash);
    if (fromHash !== null) return fromHash;
    const fromQuery = momentIndex(location.search);
    return fromQuery !== null ? fromQuery : 0;
  }
  // The page's address at the shown moment: the same page, "#tick=N".
  function link() {
    const base = location.href.replace(/#.*$/, "").replace(/[?&]tick=[^&#]*|[?&]t=[^&#]*/g, "");
    return base + "#tick=" + data.tick[index];
  }
  $("btn-link").addEventListener("click", () => {
    const url = link();
    const out = $("link-readout");
    out.value = url;
    out.hidden = false;
    out.select();
    const done = (ok) => { $("btn-link").textContent = ok ? "link copied" : "copy link"; };
    if (navigator.clipboard && navigator.clipboard.writeText) {
      navigator.clipboard.writeText(url).then(() => done(true), () => done(false));
    } else {
      done(false);
    }
  });
  window.addEventListener("hashchange", () => {
    const i = momentIndex(location.hash);
    if (i !== null) { pause(); seek(i); }
  });

  if (n === 0) {
    fail("This replay has no ticks.");
    return;
  }
  resize();
  seek(startIndex());

  // For scripts and tests: the state the page shows, and the same actions as the
  // controls.
  window.pitchlabViewer = {
    ready: true,
    ticks: n,
    events: events.map((ev) => ({ index: ev.i, kind: ev.kind, text: ev.text })),
    state: () => ({ index, tick: data.tick[index], time: data.time[index],
                    score: shownScore(index), playing, speed }),
    seek: (i) => { pause(); seek(i); },
    link,
    play,
    pause,
  };
})();
