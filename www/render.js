// Drawing the world: map, visits, path, robot, goal. Crisp at any size and pixel ratio.

export function fitCanvas(canvas, width, height) {
  const dpr = window.devicePixelRatio || 1;
  const cssW = canvas.clientWidth || 600;
  const cell = (cssW * dpr) / Math.max(width, height);
  canvas.width = Math.round(cell * width);
  canvas.height = Math.round(cell * height);
  canvas.style.aspectRatio = `${width} / ${height}`;
  return cell;
}

/** Draws one frame. `view` = { width, height, cells, visits, path, agent, goal, heading, pose, expertPath }. */
export function drawWorld(ctx, view, cell) {
  const { width, height } = view;
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, ctx.canvas.width, ctx.canvas.height);
  // Visits as a heat map under the walls.
  if (view.visits) {
    for (let i = 0; i < view.visits.length; i++) {
      const v = view.visits[i];
      if (!v) continue;
      ctx.fillStyle = `rgba(230, 80, 40, ${Math.min(0.15 + 0.12 * v, 0.8)})`;
      ctx.fillRect((i % width) * cell, Math.floor(i / width) * cell, cell, cell);
    }
  }
  ctx.fillStyle = '#222';
  for (let y = 0; y < height; y++) {
    let run = -1;
    for (let x = 0; x <= width; x++) {
      const blocked = x < width && view.cells[y * width + x];
      if (blocked && run < 0) run = x;
      if (!blocked && run >= 0) { ctx.fillRect(run * cell, y * cell, (x - run) * cell, cell); run = -1; }
    }
  }
  if (view.expertPath && view.expertPath.length > 2) polyline(ctx, view.expertPath, cell, '#2a9d8f', [cell * 0.6, cell * 0.4]);
  if (view.path && view.path.length > 2) polyline(ctx, view.path, cell, '#1d4ed8');
  drawGoal(ctx, view.goal, cell);
  drawRobot(ctx, view.pose, cell);
}

function polyline(ctx, flat, cell, color, dash = []) {
  ctx.save();
  ctx.strokeStyle = color;
  ctx.lineWidth = Math.max(1, cell * 0.25);
  ctx.setLineDash(dash);
  ctx.lineJoin = 'round';
  ctx.beginPath();
  for (let i = 0; i < flat.length; i += 2) {
    const x = (flat[i] + 0.5) * cell, y = (flat[i + 1] + 0.5) * cell;
    if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
  }
  ctx.stroke();
  ctx.restore();
}

function drawGoal(ctx, goal, cell) {
  const x = (goal.x + 0.5) * cell, y = (goal.y + 0.5) * cell, r = Math.max(cell * 0.9, 5);
  ctx.save();
  ctx.strokeStyle = '#16a34a';
  ctx.fillStyle = 'rgba(22, 163, 74, 0.25)';
  ctx.lineWidth = Math.max(2, cell * 0.2);
  ctx.beginPath(); ctx.arc(x, y, r, 0, Math.PI * 2); ctx.fill(); ctx.stroke();
  ctx.beginPath(); ctx.moveTo(x - r, y); ctx.lineTo(x + r, y); ctx.moveTo(x, y - r); ctx.lineTo(x, y + r); ctx.stroke();
  ctx.restore();
}

/** A Pioneer-style robot: a rounded body, two wheels, a heading wedge. pose = {x, y, angle} in cells. */
export function drawRobot(ctx, pose, cell) {
  const r = Math.max(cell * 0.8, 6);
  ctx.save();
  ctx.translate((pose.x + 0.5) * cell, (pose.y + 0.5) * cell);
  ctx.rotate(pose.angle);
  ctx.fillStyle = '#333';
  ctx.fillRect(-r * 0.6, -r * 1.05, r * 1.2, r * 0.3);
  ctx.fillRect(-r * 0.6, r * 0.75, r * 1.2, r * 0.3);
  ctx.fillStyle = '#d62828';
  ctx.beginPath();
  ctx.moveTo(-r * 0.8, -r * 0.8); ctx.lineTo(r * 0.5, -r * 0.8);
  ctx.quadraticCurveTo(r, -r * 0.8, r, 0); ctx.quadraticCurveTo(r, r * 0.8, r * 0.5, r * 0.8);
  ctx.lineTo(-r * 0.8, r * 0.8); ctx.closePath(); ctx.fill();
  ctx.fillStyle = '#ffd166';
  ctx.beginPath(); ctx.moveTo(r * 0.9, 0); ctx.lineTo(r * 0.1, -r * 0.4); ctx.lineTo(r * 0.1, r * 0.4); ctx.closePath(); ctx.fill();
  ctx.restore();
}

/** Draws the six GOSELO channels (channel-planar Float32Array) into six small canvases. */
export function drawChannels(canvases, data, size) {
  for (let c = 0; c < 6; c++) {
    const cv = canvases[c];
    if (cv.width !== size) { cv.width = size; cv.height = size; }
    const ctx = cv.getContext('2d');
    const img = ctx.createImageData(size, size);
    const scale = c < 3 ? 1 : 0.25;
    for (let i = 0; i < size * size; i++) {
      const v = Math.min(1, data[c * size * size + i] * scale);
      const o = i * 4;
      if (c < 3) { const g = 255 - v * 255; img.data[o] = g; img.data[o + 1] = g; img.data[o + 2] = g; }
      else { img.data[o] = 255; img.data[o + 1] = 255 - v * 200; img.data[o + 2] = 255 - v * 230; }
      img.data[o + 3] = 255;
    }
    ctx.putImageData(img, 0, 0);
  }
}

/** The eight world-direction scores as a compass rose (index 0 = east, clockwise on screen). */
export function drawRose(ctx, scores, chosen) {
  const w = ctx.canvas.width, c = w / 2;
  ctx.clearRect(0, 0, w, w);
  const finite = scores.filter(Number.isFinite);
  const lo = Math.min(...finite), hi = Math.max(...finite);
  for (let k = 0; k < 8; k++) {
    const s = scores[k];
    const t = Number.isFinite(s) && hi > lo ? (s - lo) / (hi - lo) : (Number.isFinite(s) ? 1 : 0);
    const a = (k * Math.PI) / 4, len = 8 + t * (c - 12);
    ctx.strokeStyle = k === chosen ? '#d62828' : '#555';
    ctx.lineWidth = k === chosen ? 5 : 3;
    ctx.beginPath(); ctx.moveTo(c, c); ctx.lineTo(c + Math.cos(a) * len, c + Math.sin(a) * len); ctx.stroke();
  }
}
