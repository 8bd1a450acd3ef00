// A small Chrome DevTools Protocol client for the browser tests: starts Debian's headless
// Chromium on a fresh profile, talks to it over a WebSocket of our own (RFC 6455 text frames
// on node:net, so that any Node.js from 18 on will do, no npm package) and decodes PNG
// screenshots.
import { spawn } from 'node:child_process';
import { randomBytes } from 'node:crypto';
import { connect } from 'node:net';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { inflateSync } from 'node:zlib';

export async function launchBrowser(executable = process.env.CHROMIUM ?? '/usr/bin/chromium') {
  const profile = mkdtempSync(join(tmpdir(), 'swarmplan-chromium-'));
  const args = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
                '--disable-background-networking', '--disable-component-update', '--disable-sync',
                '--hide-scrollbars', '--force-device-scale-factor=1',
                `--user-data-dir=${profile}`, '--remote-debugging-port=0', 'about:blank'];
  const proc = spawn(executable, args, { stdio: ['ignore', 'ignore', 'pipe'] });
  const url = await new Promise((resolve, reject) => {
    let text = '';
    const timer = setTimeout(() => reject(new Error(`chromium did not start: ${text}`)), 30000);
    proc.on('error', (e) => { clearTimeout(timer); reject(e); });
    proc.stderr.on('data', (chunk) => {
      text += chunk;
      const m = /DevTools listening on (ws:\/\/\S+)/.exec(text);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
  });
  const socket = await openWebSocket(url);
  const browser = new Connection(socket);
  browser.close = async () => {
    try { await browser.send('Browser.close'); } catch { /* already gone */ }
    socket.close();
    await new Promise((resolve) => { if (proc.exitCode !== null) resolve(); else proc.on('exit', resolve); });
    rmSync(profile, { recursive: true, force: true });
  };
  return browser;
}

class Connection {
  constructor(socket) {
    this.socket = socket;
    this.next = 1;
    this.pending = new Map();
    this.listeners = [];
    socket.onmessage = (event) => {
      const message = JSON.parse(event.data);
      if (message.id && this.pending.has(message.id)) {
        const { resolve, reject } = this.pending.get(message.id);
        this.pending.delete(message.id);
        if (message.error) reject(new Error(`${message.error.message} ${message.error.data ?? ''}`));
        else resolve(message.result);
      } else if (message.method) {
        for (const l of this.listeners) l(message);
      }
    };
  }
  send(method, params = {}, sessionId = undefined) {
    const id = this.next++;
    const message = { id, method, params };
    if (sessionId) message.sessionId = sessionId;
    this.socket.send(JSON.stringify(message));
    return new Promise((resolve, reject) => this.pending.set(id, { resolve, reject }));
  }
  on(listener) { this.listeners.push(listener); }

  /// A new page of `width` x `height` CSS pixels in front (a page behind it gets no animation
  /// frames); returns {send, evaluate, waitFor, screenshot, events, close}.
  async newPage(width, height) {
    const { targetId } = await this.send('Target.createTarget', { url: 'about:blank' });
    const { sessionId } = await this.send('Target.attachToTarget', { targetId, flatten: true });
    const events = [];
    this.on((m) => { if (m.sessionId === sessionId) events.push(m); });
    const send = (method, params) => this.send(method, params, sessionId);
    for (const domain of ['Page', 'Runtime', 'Log', 'Network']) await send(`${domain}.enable`);
    await send('Emulation.setDeviceMetricsOverride', { width, height, deviceScaleFactor: 1, mobile: false });
    const evaluate = async (expression) => {
      const r = await send('Runtime.evaluate', { expression, awaitPromise: true, returnByValue: true });
      if (r.exceptionDetails) throw new Error(`${expression}: ${r.exceptionDetails.exception?.description ?? r.exceptionDetails.text}`);
      return r.result.value;
    };
    const waitFor = async (expression, timeoutMs = 20000) => {
      const end = Date.now() + timeoutMs;
      for (;;) {
        const v = await evaluate(expression);
        if (v) return v;
        if (Date.now() > end) throw new Error(`timed out waiting for ${expression}`);
        await new Promise((r) => setTimeout(r, 50));
      }
    };
    const screenshot = async () => decodePng(Buffer.from((await send('Page.captureScreenshot', { format: 'png' })).data, 'base64'));
    const close = () => this.send('Target.closeTarget', { targetId });
    return { send, evaluate, waitFor, screenshot, events, close };
  }
}

/// A WebSocket client for one ws:// URL: send(text), onmessage({data}), close().
function openWebSocket(url) {
  const { hostname, port, pathname } = new URL(url);
  return new Promise((resolve, reject) => {
    const tcp = connect(Number(port), hostname);
    const ws = { onmessage: () => {}, send: null, close: () => tcp.destroy() };
    let buffer = Buffer.alloc(0), open = false, pieces = [];
    tcp.on('error', reject);
    tcp.on('connect', () => {
      tcp.write(`GET ${pathname} HTTP/1.1\r\nHost: ${hostname}:${port}\r\nUpgrade: websocket\r\n` +
                `Connection: Upgrade\r\nSec-WebSocket-Key: ${randomBytes(16).toString('base64')}\r\n` +
                'Sec-WebSocket-Version: 13\r\n\r\n');
    });
    ws.send = (text) => {
      const payload = Buffer.from(text, 'utf8'), mask = randomBytes(4);
      const n = payload.length;
      const head = n < 126 ? Buffer.from([0x81, 0x80 | n])
        : n < 65536 ? Buffer.from([0x81, 0x80 | 126, n >> 8, n & 255])
        : Buffer.concat([Buffer.from([0x81, 0x80 | 127]), (() => { const b = Buffer.alloc(8); b.writeBigUInt64BE(BigInt(n)); return b; })()]);
      for (let i = 0; i < n; ++i) payload[i] ^= mask[i & 3];
      tcp.write(Buffer.concat([head, mask, payload]));
    };
    tcp.on('data', (chunk) => {
      buffer = Buffer.concat([buffer, chunk]);
      if (!open) {
        const end = buffer.indexOf('\r\n\r\n');
        if (end < 0) return;
        const status = buffer.toString('latin1', 0, end);
        if (!/^HTTP\/1\.1 101/.test(status)) { reject(new Error(`WebSocket upgrade refused: ${status}`)); return; }
        buffer = buffer.subarray(end + 4);
        open = true;
        resolve(ws);
      }
      for (;;) {
        if (buffer.length < 2) return;
        const opcode = buffer[0] & 15, fin = (buffer[0] & 128) !== 0;
        let n = buffer[1] & 127, at = 2;
        if (n === 126) { if (buffer.length < 4) return; n = buffer.readUInt16BE(2); at = 4; }
        else if (n === 127) { if (buffer.length < 10) return; n = Number(buffer.readBigUInt64BE(2)); at = 10; }
        if (buffer.length < at + n) return;
        const payload = buffer.subarray(at, at + n);
        buffer = buffer.subarray(at + n);
        if (opcode === 8) { tcp.end(); return; }
        if (opcode === 1 || opcode === 0) {
          pieces.push(Buffer.from(payload));
          if (fin) { const data = Buffer.concat(pieces).toString('utf8'); pieces = []; ws.onmessage({ data }); }
        }
      }
    });
  });
}

/// The console errors, uncaught exceptions and log errors among a page's events.
export function pageErrors(events) {
  const out = [];
  for (const e of events) {
    if (e.method === 'Runtime.exceptionThrown') out.push(`exception: ${e.params.exceptionDetails.exception?.description ?? e.params.exceptionDetails.text}`);
    if (e.method === 'Runtime.consoleAPICalled' && (e.params.type === 'error' || e.params.type === 'assert'))
      out.push(`console.${e.params.type}: ${e.params.args.map((a) => a.value ?? a.description).join(' ')}`);
    if (e.method === 'Log.entryAdded' && e.params.entry.level === 'error') out.push(`log: ${e.params.entry.text} ${e.params.entry.url ?? ''}`);
  }
  return out;
}

/// Requests other than for the page's own file (data: and blob: URLs never leave it).
export function foreignRequests(events, pageUrl) {
  const own = pageUrl.split('#')[0];
  return events.filter((e) => e.method === 'Network.requestWillBeSent')
    .map((e) => e.params.request.url)
    .filter((u) => u.split('#')[0] !== own && !u.startsWith('data:') && !u.startsWith('blob:'));
}

/// RGBA pixels of an 8-bit, non-interlaced PNG (what Chromium writes): {width, height, at(x, y)}.
export function decodePng(png) {
  if (png.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG');
  let offset = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (offset < png.length) {
    const length = png.readUInt32BE(offset), type = png.toString('latin1', offset + 4, offset + 8);
    const data = png.subarray(offset + 8, offset + 8 + length);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[12] !== 0) throw new Error('PNG: only 8-bit non-interlaced');
      channels = { 2: 3, 6: 4, 0: 1, 4: 2 }[data[9]];
    } else if (type === 'IDAT') idat.push(data);
    offset += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels, pixels = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? pixels[y * stride + i - channels] : 0;
      const b = y > 0 ? pixels[(y - 1) * stride + i] : 0;
      const c = y > 0 && i >= channels ? pixels[(y - 1) * stride + i - channels] : 0;
      let v = line[i];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      pixels[y * stride + i] = v & 255;
    }
  }
  const at = (x, y) => {
    const k = (Math.round(y) * width + Math.round(x)) * channels;
    return channels >= 3 ? [pixels[k], pixels[k + 1], pixels[k + 2]] : [pixels[k], pixels[k], pixels[k]];
  };
  return { width, height, at };
}
