// The replay viewer, part 2 of 3 (see viewer_replay.js): draws the field from the
// replay's geometry, the ball and the robots on the page's canvas. World frame: metres,
// origin at the field centre, x along the length, y up, headings in rad
// counter-clockwise from +x.
"use strict";

// The painter of the replay `data` on `canvas` (`facts` is replayFacts(data)): fit()
// sizes the canvas to its container, draw(i, showRoles) draws tick i.
function fieldPainter(canvas, data, facts) {
  const { pretty, roleName, defenderOf } = facts;
  const F = data.field;
  const COLOURS = {
    team: ["#2f6fdf", "#f2c230"],  // FIRA blue and yellow patches (see viewer.css)
    teamText: ["#ffffff", "#1d2127"],
    grass: "#2e7d32",
    grassDark: "#2a7330",
    line: "#ffffff",
    wall: "#5d4037",
    ball: "#ff8a00",
  };
  const TRAIL_TICKS = 30;  // ball trail length (ticks; half a second at 60 Hz)

  // ---- the canvas: world <-> pixels --------------------------------------------------
  const ctx = canvas.getContext("2d");
  const margin = 0.06;  // world margin around the walls (m)
  const extentX = F.length / 2 + Math.max(F.goal_depth, 0) + margin;
  const extentY = F.width / 2 + margin;
  let scale = 1, cx = 0, cy = 0;  // pixels per metre; canvas centre (pixels)

  function fit() {
    const ratio = window.devicePixelRatio || 1;
    const cssWidth = Math.max(200, canvas.parentElement.clientWidth);
    const cssHeight = cssWidth * extentY / extentX;
    canvas.style.height = cssHeight + "px";
    canvas.width = Math.round(cssWidth * ratio);
    canvas.height = Math.round(cssHeight * ratio);
    scale = canvas.width / (2 * extentX);
    cx = canvas.width / 2;
    cy = canvas.height / 2;
  }
  const px = (x) => cx + x * scale;
  const py = (y) => cy - y * scale;  // world y is up, canvas y is down

  function rect(x0, y0, x1, y1) {
    ctx.beginPath();
    ctx.rect(px(Math.min(x0, x1)), py(Math.max(y0, y1)), Math.abs(x1 - x0) * scale,
             Math.abs(y1 - y0) * scale);
  }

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

  function draw(i, showRoles) {
    drawField(data.half[i]);
    drawBall(i);
    drawRobots(i, showRoles);
  }

  return { fit, draw };
}
