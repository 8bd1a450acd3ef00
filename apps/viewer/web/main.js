// main.js: starts the page that #meta names (run, plan or sweep) and marks the body ready
// (data-ready="1") once it is drawn; errors are shown on the page and on the console.

async function start() {
  try {
    const meta = readMeta();
    if (meta.kind === 'run')
      await runPage(meta);
    else if (meta.kind === 'plan')
      planPage(meta);
    else if (meta.kind === 'sweep')
      sweepPage(meta);
    else
      throw new Error(`unknown page kind ${meta.kind}`);
    document.body.dataset.ready = '1';
  } catch (e) {
    document.body.append(element('pre', {class: 'error'}, String(e && e.stack ? e.stack : e)));
    document.body.dataset.ready = 'error';
    console.error(e);
  }
}

start();
