// node --test: the stage's floor grid step (stage_renderer.js); the drawing itself is checked in
// the browser (tests/view/browser_test.cpp).
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const StageRenderer = require('../stage_renderer.js');

test('the grid step is 1, 2 or 5 times a power of ten, at least a quarter of the height', () => {
  assert.equal(StageRenderer.gridStep(18.9), 5); // AIST++ units: hip height 18.9
  assert.equal(StageRenderer.gridStep(1.7), 0.5); // metres
  assert.equal(StageRenderer.gridStep(170), 50); // centimetres
  assert.equal(StageRenderer.gridStep(4), 1);
});
