// node --test: the timeline's layout and scales (timeline.js), and the test hook's URL parsing.
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const Timeline = require('../timeline.js');
const TestHook = require('../test_hook.js');

test('time and x map onto each other across the plot area', () => {
  const width = 1000;
  assert.equal(Timeline.timeToX(0, 10, width), Timeline.LABEL_WIDTH);
  assert.equal(Timeline.timeToX(10, 10, width), width - 8);
  for (const t of [0, 2.5, 7.75, 10]) assert.ok(Math.abs(Timeline.xToTime(Timeline.timeToX(t, 10, width), 10, width) - t) < 1e-12);
  assert.equal(Timeline.xToTime(-50, 10, width), 0);
  assert.equal(Timeline.xToTime(5000, 10, width), 10);
});

test('the rows are the axis, then with feedback the offsets and one per limb', () => {
  assert.deepEqual(Timeline.layout(null).rows.map((r) => r.kind), ['axis']);
  const feedback = { limbs: [{ limb: 'left_arm' }, { limb: 'right_leg' }] };
  const { rows, height } = Timeline.layout(feedback);
  assert.deepEqual(rows.map((r) => r.kind), ['axis', 'offsets', 'limb', 'limb']);
  assert.equal(rows[3].limb.limb, 'right_leg');
  assert.ok(height >= rows[3].y + rows[3].height);
});

test('late offsets go below the centre line, early above, clamped at the range', () => {
  const row = { y: 100, height: 90 };
  assert.equal(Timeline.offsetToY(0, row).y, 145);
  assert.ok(Timeline.offsetToY(40, row).y > 145);
  assert.ok(Timeline.offsetToY(-40, row).y < 145);
  const far = Timeline.offsetToY(900, row);
  assert.equal(far.clamped, true);
  assert.equal(far.y, Timeline.offsetToY(Timeline.OFFSET_RANGE_MS, row).y);
});

test('ratio bars: up for more, down for less, x1.2 as long as x(1/1.2)', () => {
  const row = { y: 0, height: 26 };
  const more = Timeline.ratioBar(1.2, row);
  const less = Timeline.ratioBar(1 / 1.2, row);
  assert.equal(more.y + more.height, 13);
  assert.equal(less.y, 13);
  assert.ok(Math.abs(more.height - less.height) < 1e-12);
  assert.equal(Timeline.ratioBar(1, row).height, 0);
  assert.equal(Timeline.ratioBar(Timeline.FULL_RATIO, row).height, 11);
  assert.equal(Timeline.ratioBar(1000, row).height, 11);
});

test('ratio labels read as percentages', () => {
  assert.equal(Timeline.ratioLabel(1.21), '+21 %');
  assert.equal(Timeline.ratioLabel(0.97), '-3 %');
  assert.equal(Timeline.ratioLabel(1), '0 %');
  assert.equal(Timeline.ratioLabel(null), 'n/a');
});

test('tick steps leave room between labels', () => {
  assert.equal(Timeline.tickStep(12, 1200), 1);
  assert.equal(Timeline.tickStep(80, 800), 10);
});

test('the test hook reads its seek times from the URL', () => {
  assert.deepEqual(TestHook.parseHash('#test=seek:1.5,2.0'), [1.5, 2]);
  assert.equal(TestHook.parseHash(''), null);
  assert.equal(TestHook.parseHash('#other'), null);
});
