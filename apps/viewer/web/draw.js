// draw.js: the field view (world <-> screen with zoom and pan), colours, shapes and the
// small line chart shared by the run, plan and sweep pages.

const STATE_COLOURS = {
  calibrate: '#aec7e8',
  search: '#1f77b4',
  approach: '#ff7f0e',
  pickup: '#d62728',
  return: '#9467bd',
  dropoff: '#2ca02c',
  resume: '#17becf',
  avoid: '#e377c2',
  stopped: '#444444',
};
const SPARE_COLOURS = [
  '#8c564b', '#bcbd22', '#7f7f7f', '#393b79', '#637939', '#8c6d31', '#843c39', '#7b4173', '#3182bd',
  '#e6550d'
];
const ROVER_COLOURS = [
  '#e41a1c', '#377eb8', '#4daf4a', '#984ea3', '#ff7f00', '#a65628', '#f781bf', '#999999', '#66c2a5',
  '#fc8d62', '#8da0cb', '#e78ac3'
];

/// The colour of a state name: fixed for the behaviour's own states, else from a spare list
/// by the state's first word (so `return-home` and `return` share one).
function stateColour(name, index) {
  const key = String(name).toLowerCase();
  if (STATE_COLOURS[key]) return STATE_COLOURS[key];
  const first = key.split(/[^a-z]/)[0];
  if (STATE_COLOURS[first]) return STATE_COLOURS[first];
  return SPARE_COLOURS[(index ?? 0) % SPARE_COLOURS.length];
}

function roverColour(i) { return ROVER_COLOURS[i % ROVER_COLOURS.length]; }

/// World (field metres, y up) to canvas pixels, fitted to `bounds` with a margin; zoom about
/// a point and pan by pixels. Pure arithmetic so that tests can repeat it.
class FieldView {
  constructor(canvas, bounds) {
    this.canvas = canvas;
    this.bounds = bounds;
    this.fit();
  }
  fit() {
    const w = this.canvas.width, h = this.canvas.height, b = this.bounds, margin = 10;
    this.scale = Math.min((w - 2 * margin) / (b.x1 - b.x0), (h - 2 * margin) / (b.y1 - b.y0));
    this.ox = w / 2 - this.scale * (b.x0 + b.x1) / 2;
    this.oy = h / 2 + this.scale * (b.y0 + b.y1) / 2;
  }
  toScreen(x, y) { return [this.ox + this.scale * x, this.oy - this.scale * y]; }
  toWorld(px, py) { return [(px - this.ox) / this.scale, (this.oy - py) / this.scale]; }
  zoom(factor, px, py) {
    const [x, y] = this.toWorld(px, py);
    this.scale *= factor;
    this.ox = px - this.scale * x;
    this.oy = py + this.scale * y;
  }
  pan(dx, dy) {
    this.ox += dx;
    this.oy += dy;
  }
  apply(ctx) { ctx.setTransform(this.scale, 0, 0, -this.scale, this.ox, this.oy); }
}

function ringBounds(rings) {
  const b = {x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity};
  for (const ring of rings)
    for (const [x, y] of ring) {
      b.x0 = Math.min(b.x0, x);
      b.x1 = Math.max(b.x1, x);
      b.y0 = Math.min(b.y0, y);
      b.y1 = Math.max(b.y1, y);
    }
  return b;
}

function tracePath(ctx, ring) {
  ring.forEach(([x, y], i) => (i === 0 ? ctx.moveTo(x, y) : ctx.lineTo(x, y)));
  ctx.closePath();
}

/// The field in world units (call after view.apply): free area, rocks, walls, zone.
function drawField(ctx, view, field) {
  ctx.fillStyle = '#f4f1e8';
  ctx.beginPath();
  tracePath(ctx, field.outer);
  for (const hole of field.holes) tracePath(ctx, hole);
  ctx.fill('evenodd');
  ctx.fillStyle = '#8a8178';
  for (const hole of field.holes) {
    ctx.beginPath();
    tracePath(ctx, hole);
    ctx.fill();
  }
  ctx.lineWidth = 2 / view.scale;
  ctx.strokeStyle = '#333';
  ctx.beginPath();
  tracePath(ctx, field.outer);
  ctx.stroke();
}

function drawZone(ctx, view, zone) {
  const s = zone.side, [cx, cy] = zone.centre;
  ctx.fillStyle = 'rgba(120, 200, 120, 0.25)';
  ctx.fillRect(cx - s / 2, cy - s / 2, s, s);
  ctx.lineWidth = 1.5 / view.scale;
  ctx.strokeStyle = '#2a8a2a';
  ctx.strokeRect(cx - s / 2, cy - s / 2, s, s);
}

/// A line chart: series [{points: [[x, y]...], colour, band: [[x, lo, hi]...]}], a vertical
/// cursor at `cursor` (x units) when given. Returns the mapping for clicks.
function drawChart(canvas, series, options) {
  const ctx = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height, left = 38, right = 8, top = 8, bottom = 20;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, w, h);
  let x1 = options.xMax ?? 1, y1 = options.yMax ?? 1;
  for (const s of series)
    for (const p of s.points) {
      x1 = Math.max(x1, p[0]);
      y1 = Math.max(y1, p[1]);
    }
  for (const s of series)
    for (const p of s.band ?? []) y1 = Math.max(y1, p[2]);
  const sx = (x) => left + (w - left - right) * x / x1;
  const sy = (y) => h - bottom - (h - top - bottom) * y / y1;
  ctx.strokeStyle = '#999';
  ctx.lineWidth = 1;
  ctx.strokeRect(left, top, w - left - right, h - top - bottom);
  ctx.fillStyle = '#333';
  ctx.font = '11px sans-serif';
  ctx.fillText(String(Math.round(y1)), 4, top + 10);
  ctx.fillText('0', 4, h - bottom);
  ctx.fillText(options.xLabel ?? '', left + 4, h - 5);
  ctx.fillText(String(Math.round(x1)), w - right - 30, h - 5);
  for (const s of series) {
    if (s.band && s.band.length) {
      ctx.fillStyle = s.colour + '33';
      ctx.beginPath();
      s.band.forEach(
          (p, i) => (i ? ctx.lineTo(sx(p[0]), sy(p[2])) : ctx.moveTo(sx(p[0]), sy(p[2]))));
      for (let i = s.band.length - 1; i >= 0; --i) ctx.lineTo(sx(s.band[i][0]), sy(s.band[i][1]));
      ctx.fill();
    }
    ctx.strokeStyle = s.colour;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    s.points.forEach(
        (p, i) => (i ? ctx.lineTo(sx(p[0]), sy(p[1])) : ctx.moveTo(sx(p[0]), sy(p[1]))));
    ctx.stroke();
  }
  if (options.cursor !== undefined) {
    ctx.strokeStyle = '#c00';
    ctx.beginPath();
    ctx.moveTo(sx(options.cursor), top);
    ctx.lineTo(sx(options.cursor), h - bottom);
    ctx.stroke();
  }
  return {toX: (px) => Math.max(0, Math.min(x1, (px - left) * x1 / (w - left - right)))};
}

function element(tag, attributes, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes ?? {})) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}
