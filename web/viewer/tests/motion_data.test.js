// node --test: decoding a dance's positions and finding the pose at a time (motion_data.js).
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const zlib = require('node:zlib');
const MotionData = require('../motion_data.js');

// The writer's packing (quantised_positions.cpp, pack_steps): per coordinate track, differences
// of the int16 steps modulo 2^16, low bytes of every track first, then the high bytes.
function pack(steps, points) {
  const channels = points * 3;
  const frames = steps.length / channels;
  const n = steps.length;
  const bytes = Buffer.alloc(2 * n);
  for (let c = 0, k = 0; c < channels; c++) {
    for (let t = 0; t < frames; t++, k++) {
      const previous = t > 0 ? steps[(t - 1) * channels + c] : 0;
      const delta = (steps[t * channels + c] - previous) & 0xffff;
      bytes[k] = delta & 0xff;
      bytes[n + k] = delta >> 8;
    }
  }
  return bytes;
}

test('base64ToBytes reads what Buffer writes', () => {
  const bytes = Uint8Array.from([0, 1, 2, 250, 255, 128, 7]);
  assert.deepEqual(MotionData.base64ToBytes(Buffer.from(bytes).toString('base64')), bytes);
});

test('base64ToBytes reads the same without Uint8Array.fromBase64', (t) => {
  // Node 20 has no fromBase64; where it has, hide it to check the fallback.
  const native = Uint8Array.fromBase64;
  delete Uint8Array.fromBase64;
  t.after(() => { if (native) Uint8Array.fromBase64 = native; });
  const bytes = Uint8Array.from({ length: 300 }, (_, i) => (i * 7) % 256);
  assert.deepEqual(MotionData.base64ToBytes(Buffer.from(bytes).toString('base64')), bytes);
});

test('gunzip inflates a zlib gzip stream', async () => {
  const text = 'dancepro '.repeat(100);
  const out = await MotionData.gunzip(zlib.gzipSync(Buffer.from(text)));
  assert.equal(Buffer.from(out).toString(), text);
});

test('gunzip rejects a corrupt stream', async () => {
  const packed = zlib.gzipSync(Buffer.from('dancepro '.repeat(100)));
  packed[packed.length - 6] ^= 0xff; // break the CRC32
  await assert.rejects(MotionData.gunzip(packed));
});

test('dequantise undoes differences that wrap around 2^16', () => {
  // Steps that jump from one end of the int16 range to the other: the difference wraps.
  const steps = [32767, -32767, 0, -32767, 32767, 5];
  const origin = [1, 2, 3];
  const scale = 0.5;
  const out = MotionData.dequantise(new Uint8Array(pack(steps, 1)), 2, 1, origin, scale);
  assert.deepEqual(Array.from(out), steps.map((q, k) => origin[k % 3] + scale * q));
});

test('dequantise rejects a byte count that is not frames x points x 6', () => {
  assert.throws(() => MotionData.dequantise(new Uint8Array(10), 1, 1, [0, 0, 0], 1), /expected 6/);
});

test('decodeDance goes from the data block entry to positions', async () => {
  const steps = [1, 2, 3, 4, 5, 6, -1, -2, -3, -4, -5, -6];
  const entry = {
    name: 'a.bvh', frames: 2, frame_time: 1 / 60, points: ['Hips', 'Spine'], origin: [0, 0, 0], scale: 2,
    encoding: 'gzip-int16-delta-planes', positions: zlib.gzipSync(pack(steps, 2)).toString('base64'),
  };
  const dance = await MotionData.decodeDance(entry);
  assert.equal(dance.pointCount, 2);
  assert.deepEqual(Array.from(dance.positions), steps.map((q) => 2 * q));
});

test('decodeDance refuses an unknown encoding', async () => {
  await assert.rejects(MotionData.decodeDance({ name: 'a', encoding: 'raw' }), /unknown positions encoding/);
});

test('firstFrameDance holds the first frame as the unpacked dance does', async () => {
  const steps = [1, 2, 3, 4, 5, 6, -1, -2, -3, -4, -5, -6];
  const origin = [0.1, 0.2, 0.3];
  const scale = 1 / 3;
  const entry = {
    name: 'a.bvh', frames: 2, frame_time: 1 / 60, points: ['Hips', 'Spine'], origin, scale,
    encoding: 'gzip-int16-delta-planes', positions: zlib.gzipSync(pack(steps, 2)).toString('base64'),
    first_frame: steps.slice(0, 6).map((q, k) => origin[k % 3] + scale * q),
  };
  const first = MotionData.firstFrameDance(entry);
  const whole = await MotionData.decodeDance(entry);
  assert.equal(first.frames, 1);
  assert.deepEqual(Array.from(first.positions), Array.from(whole.positions.slice(0, 6)));
  const pose = new Float64Array(6);
  MotionData.poseAt(first, 5.0, pose); // any time: its only frame
  assert.deepEqual(Array.from(pose), Array.from(whole.positions.slice(0, 6)));
});

test('frameAtTime shows frame k at k frame times and holds the ends', () => {
  assert.deepEqual(MotionData.frameAtTime(0.5, 0.25, 10), { s: 2, i0: 2, i1: 3, w: 0 });
  const mid = MotionData.frameAtTime(0.625, 0.25, 10);
  assert.equal(mid.i0, 2);
  assert.equal(mid.w, 0.5);
  assert.deepEqual(MotionData.frameAtTime(-1, 0.25, 10), { s: 0, i0: 0, i1: 1, w: 0 });
  assert.deepEqual(MotionData.frameAtTime(100, 0.25, 10), { s: 9, i0: 9, i1: 9, w: 0 });
});

test('a 120 fps and a 60 fps dance show the same time', () => {
  for (const t of [0, 0.5, 1.25, 3]) {
    const a = MotionData.frameAtTime(t, 1 / 60, 1000);
    const b = MotionData.frameAtTime(t, 1 / 120, 2000);
    assert.ok(Math.abs(a.s / 60 - b.s / 120) < 1e-12, `t = ${t}`);
  }
});

test('poseAt interpolates linearly between the two nearest frames', () => {
  const dance = { frames: 2, frame_time: 0.1, pointCount: 1, positions: Float32Array.from([0, 10, -4, 2, 20, 4]) };
  const out = new Float64Array(3);
  const s = MotionData.poseAt(dance, 0.025, out);
  assert.ok(Math.abs(s - 0.25) < 1e-12);
  const expected = [0.5, 12.5, -2];
  for (let c = 0; c < 3; c++) assert.ok(Math.abs(out[c] - expected[c]) < 1e-12);
});

test('sideBySide puts boxes in a row centred on x = 0', () => {
  const box = { min: [0, 0, 0], max: [2, 5, 4] };
  const offsets = MotionData.sideBySide([box, box], 1);
  // Widths 2 + gap 1 + 2 = 5: the first box spans [-2.5, -0.5], the second [0.5, 2.5].
  assert.deepEqual(offsets, [[-2.5, 0, -2], [0.5, 0, -2]]);
});
