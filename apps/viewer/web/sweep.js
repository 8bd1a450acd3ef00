// sweep.js: the sweep page. One chart per setting (scenario, profile, behaviour, distribution,
// rovers, minutes, params): every strategy's mean cubes collected per minute with its 95 % interval, and a
// table of the final means.

function sweepPage(meta) {
  const summary = meta.summary;
  document.title = meta.title;
  const header = element('header');
  header.append(element('h1', {}, meta.title));
  document.body.append(header);
  const groups = new Map();
  for (const cell of summary.cells) {
    const key =
        [
          cell.scenario, cell.profile, cell.behaviour, cell.distribution, `${cell.rovers} rovers`,
          `${cell.minutes} min`, cell.params
        ].filter((s) => s !== '' && s !== undefined)
            .join(', ');
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(cell);
  }
  const strategies = [...new Set(summary.cells.map((c) => c.strategy))];
  const colourOf = (s) => roverColour(strategies.indexOf(s));
  for (const [key, cells] of groups) {
    const section = element('section', {class: 'panel'});
    section.append(element('h2', {}, key));
    const canvas = element('canvas', {class: 'curves', width: 640, height: 260});
    const table = element('table');
    const head = element('tr');
    for (const h of ['', 'strategy', 'runs', 'collected (mean)', '95 % interval', 'coverage'])
      head.append(element('th', {}, h));
    table.append(head);
    const series = [];
    for (const cell of cells) {
      const by = cell.collected_by_minute ?? [];
      const mean = (p) => (typeof p.mean === 'number' ? p.mean : 0);
      const ci = (p, i) =>
          (Array.isArray(p.ci95) && typeof p.ci95[i] === 'number' ? p.ci95[i] : mean(p));
      series.push({
        colour: colourOf(cell.strategy),
        points: [[0, 0], ...by.map((p) => [p.minute, mean(p)])],
        band: [[0, 0, 0], ...by.map((p) => [p.minute, ci(p, 0), ci(p, 1)])]
      });
      const tr = element('tr');
      const sw = element('td');
      sw.append(element('span', {class: 'swatch', style: `background:${colourOf(cell.strategy)}`}));
      const c = cell.collected ?? {};
      const fmt = (v) => (typeof v === 'number' ? v.toFixed(1) : 'n/a');
      tr.append(
          sw, element('td', {}, cell.strategy), element('td', {}, String(c.n ?? '')),
          element('td', {}, fmt(c.mean)),
          element(
              'td', {}, Array.isArray(c.ci95) ? `${fmt(c.ci95[0])} – ${fmt(c.ci95[1])}` : 'n/a'),
          element(
              'td', {},
              typeof cell.coverage?.mean === 'number' ?
                  `${(100 * cell.coverage.mean).toFixed(1)} %` :
                  'n/a'));
      table.append(tr);
    }
    drawChart(canvas, series, {xLabel: 'cubes collected by minute'});
    section.append(canvas, table);
    document.body.append(section);
  }
}
