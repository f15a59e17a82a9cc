// The dances of a `view` page: decoding the data block's positions and finding the pose at a time.
// Pure functions (no DOM), loaded by the page as a classic script and by `node --test` as a module.
//
// A dance's positions are int16 steps on a grid (p = origin + scale * q, one scale and origin per
// dance), stored per coordinate track as differences modulo 2^16 in a low and a high byte plane,
// gzip-compressed and base64-encoded (src/view/include/dancepro/view/quantised_positions.hpp says why).
'use strict';

const MotionData = (() => {
  // base64 text -> bytes: natively where the browser has Uint8Array.fromBase64 (4x faster than
  // the loop over atob's characters), else by that loop.
  function base64ToBytes(text) {
    if (typeof Uint8Array.fromBase64 === 'function') return Uint8Array.fromBase64(text);
    const binary = atob(text);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
    return bytes;
  }

  // gzip bytes -> bytes, through the browser's own inflater. The bytes go in with one write (a
  // Blob's stream would take them through the browser process in small chunks, several times
  // slower when a page opens), and Response collects what comes out.
  async function gunzip(bytes) {
    const inflater = new DecompressionStream('gzip');
    const writer = inflater.writable.getWriter();
    writer.write(bytes).catch(() => {}); // a corrupt stream rejects the read below as well
    writer.close().catch(() => {});
    return new Uint8Array(await new Response(inflater.readable).arrayBuffer());
  }

  // Packed differences -> positions (Float32Array, frames x points x 3). Each coordinate's track
  // comes whole, its differences split into a low-byte plane and a high-byte plane; the running
  // sum wraps modulo 2^16 as the writer's differences did.
  function dequantise(bytes, frames, points, origin, scale) {
    const channels = points * 3;
    const n = frames * channels;
    if (bytes.length !== 2 * n) {
      throw new Error(`positions hold ${bytes.length} bytes, expected ${2 * n}`);
    }
    const out = new Float32Array(n);
    for (let c = 0, k = 0; c < channels; c++) {
      const o = origin[c % 3];
      let running = 0;
      for (let i = c; i < n; i += channels, k++) {
        // (x << 16) >> 16 keeps the low 16 bits as a signed number: the sum modulo 2^16.
        running = ((running + (bytes[k] | (bytes[n + k] << 8))) << 16) >> 16;
        out[i] = o + scale * running;
      }
    }
    return out;
  }

  // A data block entry -> a dance ready to draw: its fields plus `positions`.
  async function decodeDance(entry) {
    if (entry.encoding !== 'gzip-int16-delta-planes') {
      throw new Error(`${entry.name}: unknown positions encoding ${entry.encoding}`);
    }
    const bytes = await gunzip(base64ToBytes(entry.positions));
    const positions = dequantise(bytes, entry.frames, entry.points.length, entry.origin, entry.scale);
    return { ...entry, positions, pointCount: entry.points.length };
  }

  // A data block entry -> a dance of one frame, its first, from the entry's plain numbers: what
  // the page draws while it unpacks the positions. Stored as float32 like the unpacked frames
  // (origin + scale * q in float64 first, as dequantise does), so the figure does not move when
  // the whole dance takes its place.
  function firstFrameDance(entry) {
    return { ...entry, frames: 1, positions: Float32Array.from(entry.first_frame), pointCount: entry.points.length };
  }

  // Where time t (seconds) falls in a dance of `frames` frames, frame k shown at k * frameTime:
  // frames i0 and i1 = i0 + 1 and the weight w of i1. Before the start it holds frame 0, after
  // the last frame it holds that frame.
  function frameAtTime(t, frameTime, frames) {
    const s = Math.min(Math.max(t / frameTime, 0), frames - 1);
    const i0 = Math.floor(s);
    const i1 = Math.min(i0 + 1, frames - 1);
    return { s, i0, i1, w: i1 === i0 ? 0 : s - i0 };
  }

  // The pose at time t: positions lerped between the two nearest frames, written into `out`
  // (points x 3); returns the frame position s.
  function poseAt(dance, t, out) {
    const { s, i0, i1, w } = frameAtTime(t, dance.frame_time, dance.frames);
    const row = dance.pointCount * 3;
    const p = dance.positions;
    const a = i0 * row;
    const b = i1 * row;
    for (let c = 0; c < row; c++) out[c] = p[a + c] + w * (p[b + c] - p[a + c]);
    return s;
  }

  // The x shift that puts each dance beside the one before (a gap of `gap` between boxes), the
  // row centred on x = 0, and the z shift that centres each box on z = 0.
  function sideBySide(boxes, gap) {
    const widths = boxes.map((b) => b.max[0] - b.min[0]);
    const total = widths.reduce((sum, w) => sum + w, 0) + gap * Math.max(boxes.length - 1, 0);
    let left = -total / 2;
    return boxes.map((b, i) => {
      const offset = [left - b.min[0], 0, -(b.min[2] + b.max[2]) / 2];
      left += widths[i] + gap;
      return offset;
    });
  }

  return { base64ToBytes, gunzip, dequantise, decodeDance, firstFrameDance, frameAtTime, poseAt, sideBySide };
})();

if (typeof module === 'object') module.exports = MotionData;
