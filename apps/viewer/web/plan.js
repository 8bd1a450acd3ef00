// plan.js: the plan page. Parts filled in their rover's colour, each rover's route with its
// direction (arrows, start and end marks), the zone, the certificate and the parts' figures.

function tint(hex, share) {
  const v = parseInt(hex.slice(1), 16);
  const mix = (c) => Math.round(c + (255 - c) * share);
  return [mix(v >> 16), mix((v >> 8) & 255), mix(v & 255)];
}

function planPage(meta) {
  const plan = meta.plan;
  const field = {outer: plan.field.outer, holes: plan.field.holes, zone: plan.field.zone};
  document.title = meta.title;
  const header = element('header');
  header.append(element('h1', {}, meta.title));
  const main = element('main');
  const canvas = element('canvas', {id: 'field', width: 800, height: 800});
  const side = element('aside');
  main.append(canvas, side);
  document.body.append(header, main);
  const view = new FieldView(canvas, ringBounds([field.outer]));
  const partColour = (i) => tint(roverColour(plan.parts[i].rover), 0.55);

  const cert = element('table', {id: 'certificate'});
  cert.append(element('caption', {}, `certificate (${plan.method}, ${plan.rovers} rovers)`));
  for (const [k, v] of Object.entries(plan.certificate)) {
    const tr = element('tr');
    tr.append(
        element('td', {}, k.replace(/_/g, ' ')),
        element('td', {}, typeof v === 'number' ? v.toPrecision(4) : String(v)));
    cert.append(tr);
  }
  const parts = element('table', {id: 'parts'});
  parts.append(element('caption', {}, 'parts'));
  const head = element('tr');
  for (const h of ['', 'part', 'rover', 'area m²', 'work m', 'path m'])
    head.append(element('th', {}, h));
  parts.append(head);
  plan.parts.forEach((p, i) => {
    const tr = element('tr');
    const [r, g, b] = partColour(i);
    const sw = element('td');
    sw.append(element('span', {class: 'swatch', style: `background:rgb(${r},${g},${b})`}));
    tr.append(
        sw, element('td', {}, String(p.index)), element('td', {}, String(p.rover)),
        element('td', {}, p.area_m2.toFixed(2)), element('td', {}, p.work_m.toFixed(1)),
        element('td', {}, (p.path?.length_m ?? 0).toFixed(1)));
    parts.append(tr);
  });
  side.append(cert, parts);

  function redraw() {
    const ctx = canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    view.apply(ctx);
    drawField(ctx, view, field);
    plan.parts.forEach((p, i) => {
      const [r, g, b] = partColour(i);
      ctx.fillStyle = `rgb(${r},${g},${b})`;
      ctx.strokeStyle = '#555';
      ctx.lineWidth = 1 / view.scale;
      for (const piece of p.pieces) {
        ctx.beginPath();
        tracePath(ctx, piece.outer);
        for (const hole of piece.holes ?? []) tracePath(ctx, hole);
        ctx.fill('evenodd');
        ctx.stroke();
      }
    });
    drawZone(ctx, view, field.zone);
    for (const route of plan.routes) {
      const w = route.waypoints, colour = roverColour(route.rover);
      if (!w.length) continue;
      ctx.strokeStyle = colour;
      ctx.lineWidth = 1.5 / view.scale;
      ctx.beginPath();
      w.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
      ctx.stroke();
      // Direction: an arrowhead every few metres along the route.
      ctx.fillStyle = colour;
      const every = 2.0, size = 7 / view.scale;
      let carry = every / 2;
      for (let i = 1; i < w.length; ++i) {
        const dx = w[i][0] - w[i - 1][0], dy = w[i][1] - w[i - 1][1], len = Math.hypot(dx, dy);
        if (len === 0) continue;
        const ux = dx / len, uy = dy / len;
        for (let s = carry; s < len; s += every) {
          const x = w[i - 1][0] + ux * s, y = w[i - 1][1] + uy * s;
          ctx.beginPath();
          ctx.moveTo(x + ux * size, y + uy * size);
          ctx.lineTo(x - uy * size * 0.5, y + ux * size * 0.5);
          ctx.lineTo(x + uy * size * 0.5, y - ux * size * 0.5);
          ctx.closePath();
          ctx.fill();
          carry = s + every - len;
        }
        if (carry >= len) carry -= len;
      }
      const [sx, sy] = w[0], [ex, ey] = w[w.length - 1];
      ctx.beginPath();
      ctx.arc(sx, sy, 5 / view.scale, 0, 2 * Math.PI);
      ctx.fill();
      ctx.lineWidth = 2 / view.scale;
      ctx.strokeRect(ex - 4 / view.scale, ey - 4 / view.scale, 8 / view.scale, 8 / view.scale);
    }
  }
  let drag = null;
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    view.zoom(
        e.deltaY < 0 ? 1.2 : 1 / 1.2, e.offsetX * canvas.width / canvas.clientWidth,
        e.offsetY * canvas.height / canvas.clientHeight);
    redraw();
  }, {passive: false});
  canvas.addEventListener('mousedown', (e) => {
    drag = [e.offsetX, e.offsetY];
  });
  window.addEventListener('mouseup', () => {
    drag = null;
  });
  canvas.addEventListener('mousemove', (e) => {
    if (!drag) return;
    view.pan(
        (e.offsetX - drag[0]) * canvas.width / canvas.clientWidth,
        (e.offsetY - drag[1]) * canvas.height / canvas.clientHeight);
    drag = [e.offsetX, e.offsetY];
    redraw();
  });
  redraw();
  window.swarmplanViewer = {view, partColour};
}
