// run.js: the run page. Plays a round from trace.csv's frames and the replay recorder's
// events: field, coverage heat map, shared map cells, cubes, trails, camera footprints, sonar
// cones, rovers; score chart with a cursor; play, pause, speed, seek, frame steps, keys,
// zoom and pan, a rover's state timeline and counters; #t=SECONDS.

const SPEEDS = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];
const CUBE_COLOURS =
    ['#d4a000', '#7a7a7a', '#1a9a1a', '#e0561b'];  // field, carried, collected, pushed
const CUBE_NAMES = ['on the ground', 'carried', 'collected', 'pushed'];

function heatColour(level) {
  const a = Math.min(1, 0.15 + level * 0.09);
  const g = Math.max(0, 220 - level * 18);
  return [255, g, 40, Math.round(255 * a * 0.6)];
}

async function runPage(meta) {
  const {columns: c} = await readColumns();
  const n = meta.rovers, F = meta.frames, times = c.t, g = meta.geometry;
  const at = (col, r, f) => col[r * F + f];

  // ------------------------------------------------------------------ layout
  document.title = meta.title;
  const header = element('header');
  header.append(element('h1', {}, meta.title));
  const scoreBox = element('div', {class: 'score'});
  const scoreEl = element('span', {id: 'score'}, '0');
  const timeEl = element('span', {id: 'time'}, '0.0 s');
  scoreBox.append(
      'collected ', scoreEl, ` / ${meta.summary.cubes_total ?? meta.cubes}`, ' at ', timeEl);
  header.append(scoreBox);
  const main = element('main');
  const canvas = element('canvas', {id: 'field', width: 800, height: 800});
  const side = element('aside');
  main.append(canvas, side);
  const controls = element('div', {class: 'controls'});
  const playButton = element('button', {id: 'play', title: 'play / pause (space)'}, 'play');
  const back = element('button', {id: 'step-back', title: 'one frame back (left arrow)'}, '<');
  const fwd = element('button', {id: 'step-forward', title: 'one frame on (right arrow)'}, '>');
  const speedSelect = element('select', {id: 'speed', title: 'playback speed (+/-)'});
  for (const s of SPEEDS) speedSelect.append(element('option', {value: s}, `${s}x`));
  speedSelect.value = '10';
  const seek = element(
      'input', {id: 'seek', type: 'range', min: 0, max: times[F - 1] / 1000, step: 0.1, value: 0});
  controls.append(playButton, back, fwd, speedSelect, seek);
  const chart = element('canvas', {id: 'chart', width: 800, height: 140});
  document.body.append(header, main, controls, chart);

  const toggles = {};
  const toggleBox = element('fieldset');
  toggleBox.append(element('legend', {}, 'show'));
  const addToggle = (key, label, on) => {
    const box = element('input', {type: 'checkbox', id: `show-${key}`});
    box.checked = on;
    box.addEventListener('change', () => {
      toggles[key] = box.checked;
      if (key === 'visited' || key === 'obstacles') repaintMap();
      redraw();
    });
    toggles[key] = on;
    const l = element('label');
    l.append(box, ' ' + label);
    toggleBox.append(l, element('br'));
  };
  addToggle('trails', 'trails (last 60 s)', true);
  addToggle('camera', 'camera footprints', false);
  addToggle('sonar', 'sonar cones', false);
  addToggle('visited', 'shared map: visited', true);
  addToggle('obstacles', 'shared map: obstacles', true);
  addToggle('coverage', 'camera coverage', true);
  side.append(toggleBox);
  const legend = element('fieldset');
  legend.append(element('legend', {}, 'rover states'));
  meta.states.forEach((s, i) => {
    const item = element('div');
    item.append(
        element('span', {class: 'swatch', style: `background:${stateColour(s, i)}`}), ' ' + s);
    legend.append(item);
  });
  CUBE_NAMES.forEach((s, i) => {
    const item = element('div');
    item.append(
        element('span', {class: 'swatch', style: `background:${CUBE_COLOURS[i]}`}), ' cube ' + s);
    legend.append(item);
  });
  side.append(legend);
  const roverPanel = element('fieldset', {id: 'rover-panel'});
  side.append(roverPanel);
  if (!meta.replay)
    side.append(element(
        'p', {class: 'note'},
        'No replay.bin in this run: cubes, map and coverage are not shown ' +
            '(run `swarmplan sim --replay`).'));

  const view = new FieldView(canvas, ringBounds([meta.field.outer]));

  // ------------------------------------------------------------------ grids and cubes
  const layer = (cols, rows) => {
    const off = document.createElement('canvas');
    off.width = Math.max(1, cols);
    off.height = Math.max(1, rows);
    const ctx = off.getContext('2d');
    return {canvas: off, ctx, image: ctx.createImageData(off.width, off.height), dirty: true};
  };
  const cov = meta.coverage;
  const covLayer = layer(cov?.cols ?? 1, cov?.rows ?? 1);
  const covReplay = eventReplayer(
      c.vt ?? [],
      () => {
        covLayer.image.data.fill(0);
        covLayer.cells = 0;
        covLayer.dirty = true;
      },
      (i) => {
        const k = 4 * (c.vr[i] * covLayer.canvas.width + c.vc[i]);
        covLayer.image.data.set(heatColour(c.vv[i]), k);
        covLayer.cells = (covLayer.cells ?? 0) + 1;
        covLayer.dirty = true;
      });
  const fb = ringBounds([meta.field.outer]);
  const mres = meta.map?.resolution ?? 0.1;
  const mc0 = Math.floor(fb.x0 / mres) - 1, mr0 = Math.floor(fb.y0 / mres) - 1;
  const mapCols = Math.ceil(fb.x1 / mres) + 1 - mc0, mapRows = Math.ceil(fb.y1 / mres) + 1 - mr0;
  // Both layers of the shared map in one picture (one drawImage a frame): bit 1 visited,
  // bit 2 obstacle per cell; the toggles choose what is painted.
  const mapLayer = layer(mapCols, mapRows);
  const mapState = new Uint8Array(mapCols * mapRows);
  const paintMapCell = (k) => {
    const s = mapState[k];
    const colour = s & 2 && toggles.obstacles ? [200, 0, 0, 200] :
        s & 1 && toggles.visited              ? [40, 90, 220, 120] :
                                                [0, 0, 0, 0];
    mapLayer.image.data.set(colour, 4 * k);
  };
  const repaintMap = () => {
    for (let k = 0; k < mapState.length; ++k)
      if (mapState[k]) paintMapCell(k);
    mapLayer.dirty = true;
  };
  const mapReplay = eventReplayer(
      c.mt ?? [],
      () => {
        mapState.fill(0);
        mapLayer.image.data.fill(0);
        mapLayer.cells = 0;
        mapLayer.dirty = true;
      },
      (i) => {
        const col = c.mc[i] - mc0, row = c.mr[i] - mr0;
        if (col < 0 || row < 0 || col >= mapCols || row >= mapRows) return;
        const k = row * mapCols + col;
        const bit = c.ml[i] === 1 ? 2 : 1;  // value 0: the cell left the layer
        mapState[k] = c.mv[i] ? mapState[k] | bit : mapState[k] & ~bit;
        mapLayer.cells = (mapLayer.cells ?? 0) + 1;
        paintMapCell(k);
        mapLayer.dirty = true;
      });
  const cubeCount = meta.cubes;
  const cube = {
    state: new Int8Array(cubeCount),
    x: new Float64Array(cubeCount),
    y: new Float64Array(cubeCount),
    carrier: new Int32Array(cubeCount)
  };
  const resetCubes = () => {
    for (let i = 0; i < cubeCount; ++i) {
      cube.state[i] = 0;
      cube.x[i] = c.cube0x[i] / 100;
      cube.y[i] = c.cube0y[i] / 100;
      cube.carrier[i] = -1;
    }
  };
  resetCubes();
  const cubeReplay = eventReplayer(c.ct ?? [], resetCubes, (i) => {
    const k = c.cc[i];
    cube.state[k] = c.cs[i];
    cube.x[k] = c.cx[i] / 100;
    cube.y[k] = c.cy[i] / 100;
    cube.carrier[k] = c.cr[i];
  });
  const counterAt = (r, f) => {
    const out = {pickups: 0, failedGrabs: 0, dropoffs: 0};
    for (let i = 0; i < (c.kt ?? []).length && c.kt[i] <= f; ++i)
      if (c.kr[i] === r) {
        out.pickups = c.kp[i];
        out.failedGrabs = c.kg[i];
        out.dropoffs = c.kd[i];
      }
    return out;
  };

  // ------------------------------------------------------------------ state of the player
  let time = 0, playing = false, speedIndex = SPEEDS.indexOf(10), selected = -1;
  const frameTime = (f) => times[f] / 1000;
  const pose = (r, f, u) => {
    const x0 = at(c.x, r, f) / 100, y0 = at(c.y, r, f) / 100, a0 = at(c.yaw, r, f) / 1000;
    if (u <= 0 || f + 1 >= F) return [x0, y0, a0];
    const x1 = at(c.x, r, f + 1) / 100, y1 = at(c.y, r, f + 1) / 100;
    let da = at(c.yaw, r, f + 1) / 1000 - a0;
    da -= 2 * Math.PI * Math.round(da / (2 * Math.PI));
    return [x0 + u * (x1 - x0), y0 + u * (y1 - y0), a0 + u * da];
  };
  const scoreSeries = [
    {colour: '#1a7a1a', points: Array.from({length: F}, (_, f) => [frameTime(f), c.collected[f]])}
  ];
  let chartMap = null;

  function currentFrame() {
    const f = frameAt(times, time);
    const u = f + 1 < F ? (time * 1000 - times[f]) / (times[f + 1] - times[f]) : 0;
    return [f, Math.max(0, Math.min(1, u))];
  }

  function drawLayer(ctx, l, x, y, w, h) {
    if (l.dirty) {
      l.ctx.putImageData(l.image, 0, 0);
      l.dirty = false;
    }
    ctx.drawImage(l.canvas, x, y, w, h);
  }

  function redraw() {
    const [f, u] = currentFrame();
    covReplay.to(f);
    mapReplay.to(f);
    cubeReplay.to(f);
    const ctx = canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    view.apply(ctx);
    ctx.imageSmoothingEnabled = false;
    drawField(ctx, view, meta.field);
    if (cov && toggles.coverage && covLayer.cells)
      drawLayer(
          ctx, covLayer, cov.origin[0], cov.origin[1], cov.cols * cov.resolution,
          cov.rows * cov.resolution);
    if ((toggles.visited || toggles.obstacles) && mapLayer.cells)
      drawLayer(ctx, mapLayer, mc0 * mres, mr0 * mres, mapCols * mres, mapRows * mres);
    drawZone(ctx, view, meta.field.zone);

    const poses = [];
    for (let r = 0; r < n; ++r) poses.push(pose(r, f, u));
    if (toggles.trails) {
      const back = Math.max(
          1, Math.round(60000 / Math.max(1, (times[F - 1] - times[0]) / Math.max(1, F - 1))));
      ctx.lineWidth = 1.2 / view.scale;
      for (let r = 0; r < n; ++r) {
        ctx.strokeStyle = roverColour(r) + '99';
        ctx.beginPath();
        for (let k = Math.max(0, f - back); k <= f; ++k) {
          const x = at(c.x, r, k) / 100, y = at(c.y, r, k) / 100;
          k === Math.max(0, f - back) ? ctx.moveTo(x, y) : ctx.lineTo(x, y);
        }
        ctx.lineTo(poses[r][0], poses[r][1]);
        ctx.stroke();
      }
    }
    if (toggles.sonar) {
      ctx.fillStyle = 'rgba(100, 100, 255, 0.08)';
      ctx.strokeStyle = 'rgba(100, 100, 255, 0.4)';
      ctx.lineWidth = 1 / view.scale;
      for (const [x, y, a] of poses)
        for (const aim of [g.sonar.side, 0, -g.sonar.side]) {
          const mx = x + g.sonar.mount * Math.cos(a), my = y + g.sonar.mount * Math.sin(a);
          ctx.beginPath();
          ctx.moveTo(mx, my);
          ctx.arc(mx, my, g.sonar.max, a + aim - g.sonar.half, a + aim + g.sonar.half);
          ctx.closePath();
          ctx.fill();
          ctx.stroke();
        }
    }
    if (toggles.camera) {
      ctx.fillStyle = 'rgba(255, 200, 0, 0.25)';
      const hw = Math.tan(g.camera.fov / 2);
      for (const [x, y, a] of poses) {
        const cs = Math.cos(a), sn = Math.sin(a);
        const p = (d, s) => [x + d * cs - s * sn, y + d * sn + s * cs];
        const q = [
          p(g.camera.near, hw * g.camera.near), p(g.camera.near, -hw * g.camera.near),
          p(g.camera.far, -hw * g.camera.far), p(g.camera.far, hw * g.camera.far)
        ];
        ctx.beginPath();
        tracePath(ctx, q);
        ctx.fill();
      }
    }
    const cs = Math.max(g.cubeSize, 3 / view.scale);
    for (let i = 0; i < cubeCount; ++i) {
      let x = cube.x[i], y = cube.y[i];
      if (cube.state[i] === 1) {
        const r = cube.carrier[i];
        if (r < 0 || r >= n) continue;
        const [rx, ry, ra] = poses[r];
        x = rx + g.gripperReach * Math.cos(ra);
        y = ry + g.gripperReach * Math.sin(ra);
      }
      ctx.fillStyle = CUBE_COLOURS[cube.state[i]] ?? '#000';
      ctx.fillRect(x - cs / 2, y - cs / 2, cs, cs);
    }
    for (let r = 0; r < n; ++r) {
      const [x, y, a] = poses[r];
      const state = meta.states[at(c.state, r, f)];
      ctx.save();
      ctx.translate(x, y);
      ctx.rotate(a);
      ctx.fillStyle = stateColour(state, at(c.state, r, f));
      ctx.fillRect(-g.length / 2, -g.width / 2, g.length, g.width);
      ctx.fillStyle = '#ffffff';  // the heading: a notch at the front
      ctx.beginPath();
      ctx.moveTo(g.length / 2, 0);
      ctx.lineTo(g.length / 2 - g.length * 0.3, g.width * 0.25);
      ctx.lineTo(g.length / 2 - g.length * 0.3, -g.width * 0.25);
      ctx.closePath();
      ctx.fill();
      if (r === selected) {
        ctx.strokeStyle = '#000';
        ctx.lineWidth = 2 / view.scale;
        ctx.strokeRect(-g.length / 2 - 0.05, -g.width / 2 - 0.05, g.length + 0.1, g.width + 0.1);
      }
      ctx.restore();
    }

    scoreEl.textContent = String(c.collected[f]);
    timeEl.textContent = `${time.toFixed(1)} s`;
    seek.value = time;
    document.body.dataset.frame = String(f);
    document.body.dataset.time = String(frameTime(f));
    chartMap = drawChart(
        chart, scoreSeries,
        {cursor: time, xMax: frameTime(F - 1), xLabel: 'cubes collected over time (s)'});
    if (selected >= 0) drawRoverPanel(f);
  }

  function drawRoverPanel(f) {
    roverPanel.replaceChildren(element('legend', {}, `rover ${selected}`));
    const state = meta.states[at(c.state, selected, f)];
    const k = counterAt(selected, f);
    let distance = 0;
    for (let j = 1; j <= f; ++j)
      distance += Math.hypot(
                      at(c.x, selected, j) - at(c.x, selected, j - 1),
                      at(c.y, selected, j) - at(c.y, selected, j - 1)) /
          100;
    const table = element('table', {id: 'rover-counters'});
    for (const [name, value] of [
             ['state', state], ['carrying', at(c.carry, selected, f) ? 'yes' : 'no'],
             ['pickups', k.pickups], ['failed grabs', k.failedGrabs], ['drop-offs', k.dropoffs],
             ['distance', `${distance.toFixed(1)} m`]]) {
      const tr = element('tr');
      tr.append(element('td', {}, name), element('td', {}, String(value)));
      table.append(tr);
    }
    const timeline = element('canvas', {id: 'rover-timeline', width: 260, height: 24});
    const tctx = timeline.getContext('2d');
    for (let j = 0; j < F; ++j) {
      const s = at(c.state, selected, j);
      tctx.fillStyle = stateColour(meta.states[s], s);
      const x0 = Math.floor(260 * j / F), x1 = Math.ceil(260 * (j + 1) / F);
      tctx.fillRect(x0, 0, x1 - x0, 18);
    }
    tctx.fillStyle = '#000';
    tctx.fillRect(Math.round(260 * f / Math.max(1, F - 1)) - 1, 0, 2, 24);
    roverPanel.append(element('div', {}, 'state timeline'), timeline, table);
  }

  // ------------------------------------------------------------------ input
  const setTime = (t) => {
    time = Math.max(0, Math.min(frameTime(F - 1), t));
    redraw();
  };
  const step = (d) => {
    playing = false;
    playButton.textContent = 'play';
    setTime(frameTime(Math.max(0, Math.min(F - 1, currentFrame()[0] + d))));
  };
  const togglePlay = () => {
    playing = !playing;
    if (playing && time >= frameTime(F - 1)) time = 0;
    playButton.textContent = playing ? 'pause' : 'play';
    last = performance.now();
    if (playing) requestAnimationFrame(tick);
  };
  let last = performance.now();
  function tick(now) {
    if (!playing) return;
    setTime(time + (now - last) / 1000 * SPEEDS[speedIndex]);
    last = now;
    if (time >= frameTime(F - 1)) {
      playing = false;
      playButton.textContent = 'play';
      return;
    }
    requestAnimationFrame(tick);
  }
  playButton.addEventListener('click', togglePlay);
  back.addEventListener('click', () => step(-1));
  fwd.addEventListener('click', () => step(1));
  speedSelect.addEventListener('change', () => {
    speedIndex = SPEEDS.indexOf(Number(speedSelect.value));
  });
  seek.addEventListener('input', () => setTime(Number(seek.value)));
  chart.addEventListener('click', (e) => {
    if (chartMap) setTime(chartMap.toX(e.offsetX * chart.width / chart.clientWidth));
  });
  document.addEventListener('keydown', (e) => {
    // The seek bar moves itself with the arrows; other inputs keep their keys.
    if (e.target === seek && e.key.startsWith('Arrow')) return;
    if (e.target.tagName === 'INPUT' && e.target.type !== 'checkbox' && e.target.type !== 'range')
      return;
    if (e.key === ' ') {
      togglePlay();
      e.preventDefault();
    } else if (e.key === 'ArrowRight') {
      step(e.shiftKey ? 10 : 1);
      e.preventDefault();
    } else if (e.key === 'ArrowLeft') {
      step(e.shiftKey ? -10 : -1);
      e.preventDefault();
    } else if (e.key === 'Home')
      setTime(0);
    else if (e.key === 'End')
      setTime(frameTime(F - 1));
    else if (e.key === '+' || e.key === '=') {
      speedIndex = Math.min(SPEEDS.length - 1, speedIndex + 1);
      speedSelect.value = SPEEDS[speedIndex];
    } else if (e.key === '-') {
      speedIndex = Math.max(0, speedIndex - 1);
      speedSelect.value = SPEEDS[speedIndex];
    } else if (e.key === '0') {
      view.fit();
      redraw();
    }
  });
  const canvasPoint = (e) =>
      [e.offsetX * canvas.width / canvas.clientWidth,
       e.offsetY * canvas.height / canvas.clientHeight];
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const [px, py] = canvasPoint(e);
    view.zoom(e.deltaY < 0 ? 1.2 : 1 / 1.2, px, py);
    redraw();
  }, {passive: false});
  let drag = null;
  canvas.addEventListener('mousedown', (e) => {
    drag = {p: canvasPoint(e), moved: false};
  });
  window.addEventListener('mouseup', (e) => {
    if (drag && !drag.moved && e.target === canvas) {
      const [wx, wy] = view.toWorld(...canvasPoint(e));
      const [f, u] = currentFrame();
      let best = -1, bestD = Math.max(0.5, 10 / view.scale);
      for (let r = 0; r < n; ++r) {
        const [x, y] = pose(r, f, u);
        const d = Math.hypot(x - wx, y - wy);
        if (d < bestD) {
          best = r;
          bestD = d;
        }
      }
      selected = best;
      if (best < 0) roverPanel.replaceChildren();
      redraw();
    }
    drag = null;
  });
  canvas.addEventListener('mousemove', (e) => {
    if (!drag) return;
    const p = canvasPoint(e);
    if (Math.hypot(p[0] - drag.p[0], p[1] - drag.p[1]) > 3) drag.moved = true;
    if (drag.moved) {
      view.pan(p[0] - drag.p[0], p[1] - drag.p[1]);
      drag.p = p;
      redraw();
    }
  });
  const fromHash = () => {
    const m = /(?:^#|&)t=([0-9.]+)/.exec(location.hash);
    setTime(m ? Number(m[1]) : 0);
  };
  window.addEventListener('hashchange', fromHash);
  fromHash();
  window.swarmplanViewer = {
    view,
    stateColour,
    seek: setTime,
    frameTime() { return frameTime(currentFrame()[0]); },
    select(r) {
      selected = r;
      redraw();
    },
  };
}
