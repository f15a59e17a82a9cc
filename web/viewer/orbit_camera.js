// A perspective camera that orbits a target: yaw about the vertical (y) axis, pitch above the
// horizon, distance from the target. BVH worlds are y-up, so the floor is the x-z plane.
// Pure math (no DOM): the page moves it with the mouse, `node --test` checks the projection.
'use strict';

const OrbitCamera = (() => {
  const MAX_PITCH = 1.45; // just short of straight down, where the view's "up" is undefined

  function create(target, distance) {
    return { target: target.slice(), distance, yaw: 0, pitch: 0.2, fov: 0.7 };
  }

  function eye(camera) {
    const cp = Math.cos(camera.pitch);
    return [
      camera.target[0] + camera.distance * cp * Math.sin(camera.yaw),
      camera.target[1] + camera.distance * Math.sin(camera.pitch),
      camera.target[2] + camera.distance * cp * Math.cos(camera.yaw),
    ];
  }

  // The view basis: right, up and forward (towards the target), unit vectors.
  function basis(camera) {
    const e = eye(camera);
    const f = [camera.target[0] - e[0], camera.target[1] - e[1], camera.target[2] - e[2]];
    const fl = Math.hypot(f[0], f[1], f[2]);
    f[0] /= fl; f[1] /= fl; f[2] /= fl;
    // right = forward x world-up, normalised; up = right x forward.
    const r = [-f[2], 0, f[0]];
    const rl = Math.hypot(r[0], r[2]);
    r[0] /= rl; r[2] /= rl;
    const u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
    return { eye: e, right: r, up: u, forward: f };
  }

  // A projector for a viewport of width x height pixels: (x, y, z) -> [sx, sy, depth], depth the
  // distance along the view direction (<= 0: behind the eye).
  function projector(camera, width, height) {
    const { eye: e, right: r, up: u, forward: f } = basis(camera);
    const focal = (0.5 * height) / Math.tan(camera.fov / 2);
    return (x, y, z) => {
      const dx = x - e[0];
      const dy = y - e[1];
      const dz = z - e[2];
      const depth = dx * f[0] + dy * f[1] + dz * f[2];
      const vx = dx * r[0] + dy * r[1] + dz * r[2];
      const vy = dx * u[0] + dy * u[1] + dz * u[2];
      return [width / 2 + (focal * vx) / depth, height / 2 - (focal * vy) / depth, depth];
    };
  }

  // A drag of (dx, dy) pixels turns the camera; a wheel step of `steps` zooms by 10 % per step.
  function orbit(camera, dx, dy) {
    camera.yaw -= dx * 0.01;
    camera.pitch = Math.min(MAX_PITCH, Math.max(-MAX_PITCH, camera.pitch + dy * 0.01));
  }
  function zoom(camera, steps, minDistance, maxDistance) {
    camera.distance = Math.min(maxDistance, Math.max(minDistance, camera.distance * Math.pow(1.1, steps)));
  }

  // The distance at which a sphere of `radius` around the target fills the view's height.
  function fitDistance(radius, fov) {
    return radius / Math.sin(fov / 2);
  }

  return { create, eye, basis, projector, orbit, zoom, fitDistance, MAX_PITCH };
})();

if (typeof module === 'object') module.exports = OrbitCamera;
