// node --test: the orbit camera's projection (orbit_camera.js).
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const OrbitCamera = require('../orbit_camera.js');

const close = (a, b, tol = 1e-9) => assert.ok(Math.abs(a - b) <= tol, `${a} vs ${b}`);

test('the target projects to the centre of the viewport at its distance', () => {
  const camera = OrbitCamera.create([1, 2, 3], 10);
  camera.yaw = 0.7;
  camera.pitch = -0.3;
  const [x, y, depth] = OrbitCamera.projector(camera, 800, 600)(1, 2, 3);
  close(x, 400);
  close(y, 300);
  close(depth, 10);
});

test('from the front, +x is right and +y is up on the screen', () => {
  const camera = OrbitCamera.create([0, 0, 0], 10);
  camera.pitch = 0;
  const project = OrbitCamera.projector(camera, 800, 600);
  assert.ok(project(1, 0, 0)[0] > 400);
  assert.ok(project(0, 1, 0)[1] < 300);
  // A point at the edge of the vertical field of view lands on the top edge.
  const top = 10 * Math.tan(camera.fov / 2);
  close(project(0, top, 0)[1], 0, 1e-6);
});

test('a point behind the eye has a negative depth', () => {
  const camera = OrbitCamera.create([0, 0, 0], 10);
  assert.ok(OrbitCamera.projector(camera, 100, 100)(0, 0, 30)[2] < 0);
});

test('orbit keeps the pitch short of the poles and zoom within its limits', () => {
  const camera = OrbitCamera.create([0, 0, 0], 10);
  OrbitCamera.orbit(camera, 0, 1e6);
  assert.equal(camera.pitch, OrbitCamera.MAX_PITCH);
  OrbitCamera.zoom(camera, 100, 1, 20);
  assert.equal(camera.distance, 20);
  OrbitCamera.zoom(camera, -100, 1, 20);
  assert.equal(camera.distance, 1);
});

test('fitDistance puts a sphere of the radius just inside the view', () => {
  const radius = 2;
  const camera = OrbitCamera.create([0, 0, 0], 0);
  camera.distance = OrbitCamera.fitDistance(radius, camera.fov);
  camera.pitch = 0;
  // The sphere's topmost silhouette point, where the tangent from the eye touches it: it lands
  // on the top edge of the viewport.
  const d = camera.distance;
  const tangent = Math.sqrt(d * d - radius * radius);
  const y = (tangent * radius) / d;
  const z = d - (tangent * tangent) / d;
  const [, sy] = OrbitCamera.projector(camera, 800, 600)(0, y, z);
  close(sy, 0, 1e-6);
});
