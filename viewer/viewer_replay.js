// The replay viewer, part 1 of 3: what the page derives from the replay data. The page
// loads viewer_replay.js, viewer_field.js and viewer.js in this order (`pitchlab view`
// inlines them, concatenated, as one script); viewer.js reads the data and runs the page.
// The data is the JSON written by viewer/viewer_page.cc (its header
// documents every key).
"use strict";
// Team indices and robots per team, as the data numbers them.
const HOME = 0, AWAY = 1, ROBOTS = 5;

// Names and derived per-tick facts of the replay `data`, and its event list.
function replayFacts(data) {
  const n = data.n;
  const teams = [data.home, data.away];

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

  function callHeadline(e) {
    const call = data.calls[e[1]];
    const team = e[2] === HOME || e[2] === AWAY ? teams[e[2]].name + " (" + teamWord(e[2]) + ")" : "";
    const foul = e[3] > 0 ? pretty(data.fouls[e[3]]) : "";
    switch (call) {
      case "goal": return "GOAL " + team + (e[7] ? " (own goal)" : "");
      case "disallowed_goal": return "goal disallowed: " + team + (foul ? ", " + foul : "");
      case "foul": return "foul by " + team + (foul ? ": " + foul : "");
      case "goal_area_stalemate": return "stalemate in the goal area of " + team;
      default: return pretty(call) + (team ? " " + team : "");
    }
  }
  // The rule that made the call and the restart that follows (events' fields 4 to 9):
  // a stalemate free ball and a pinned ball read differently.
  function callDetail(e) {
    const parts = [];
    const rule = e[4] > 0 ? data.rules[e[4]] : "";
    const call = data.calls[e[1]];
    if (rule && rule !== call) parts.push("rule " + pretty(rule));
    const restart = e[5] > 0 ? data.restarts[e[5]] : "";
    if (restart) {
      let r = pretty(restart) + (e[6] === HOME || e[6] === AWAY ? " for " + teamWord(e[6]) : "");
      if (restart === "free_ball") r += " at (" + e[8].toFixed(2) + ", " + e[9].toFixed(2) + ")";
      parts.push(r);
    }
    return parts.length ? " \u2014 " + parts.join("; ") : "";
  }
  const callText = (e) => callHeadline(e) + callDetail(e);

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

  // Which team defends the goal at x = sign * length / 2 in `half`: the home team
  // attacks +x in the first half, and the sides change at half time.
  const defenderOf = (sign, half) => ((sign < 0) === (half === 0) ? HOME : AWAY);

  return { teams, callAt, shownScore, pretty, callText, events, roleName, modeName,
           defenderOf };
}
