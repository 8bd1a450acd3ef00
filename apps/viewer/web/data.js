// data.js: reads what the page carries. #meta is JSON; #blob (run pages) is base64 of a
// zlib-compressed (or plain) container: "SPV1", u32 length of a JSON header, the header,
// zero padding to 4 bytes, then int32 little-endian columns in the header's order. A column
// marked delta holds differences to the previous value (docs/VIEWER.md).

function readMeta() { return JSON.parse(document.getElementById('meta').textContent); }

function base64Bytes(text) {
  const binary = atob(text.replace(/\s+/g, ''));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

async function inflate(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

async function readColumns() {
  const element = document.getElementById('blob');
  if (!element) return {header: {}, columns: {}};
  let bytes = base64Bytes(element.textContent);
  const isPlain = bytes[0] === 0x53 && bytes[1] === 0x50 && bytes[2] === 0x56 && bytes[3] === 0x31;
  if (!isPlain) bytes = await inflate(bytes);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const headerLength = view.getUint32(4, true);
  const header = JSON.parse(new TextDecoder().decode(bytes.subarray(8, 8 + headerLength)));
  let offset = 8 + headerLength;
  offset += (4 - (offset % 4)) % 4;
  const columns = {};
  for (const c of header.columns) {
    const values = new Int32Array(
        bytes.buffer.slice(bytes.byteOffset + offset, bytes.byteOffset + offset + 4 * c.n));
    offset += 4 * c.n;
    if (c.delta)
      for (let i = 1; i < values.length; ++i) values[i] += values[i - 1];
    columns[c.name] = values;
  }
  return {header, columns};
}

/// Index of the last frame whose time (ms, ascending) is <= t (s); 0 before the first.
function frameAt(times, t) {
  const ms = Math.round(t * 1000);
  let lo = 0, hi = times.length - 1;
  if (hi < 0 || ms <= times[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= ms)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

/// Applies time-ordered events (frame column `frames`) up to frame f, restarting from
/// `reset()` when going back. Returns the replayer; call to(f).
function eventReplayer(frames, reset, apply) {
  let next = 0, at = -1;
  return {
    to(f) {
      if (f < at) {
        reset();
        next = 0;
      }
      while (next < frames.length && frames[next] <= f) apply(next++);
      at = f;
    },
  };
}
