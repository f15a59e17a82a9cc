// The stage: the dances as skeletons in 3D on a floor grid with their shadows, drawn on a 2D
// canvas through the orbit camera (orbit_camera.js), far things first (the painter's algorithm).
// `view` is the page's state (viewer.js): camera, scene layout, decoded dances, pose buffers.
'use strict';

const StageRenderer = (() => {
  const NO_LIMB_COLOUR = '#6c757d'; // a skeleton no joint map fits

  // A grid step of 1, 2 or 5 times a power of ten, about a quarter of the figure's height.
  function gridStep(height) {
    const raw = height / 4;
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    return [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw);
  }

  function drawFloor(ctx, project, scene) {
    const step = gridStep(scene.height);
    const extent = Math.ceil((scene.half + scene.height) / step) * step;
    ctx.strokeStyle = '#dcdcdc';
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let v = -extent; v <= extent + 1e-9; v += step) {
      for (const [a, b] of [[[v, -extent], [v, extent]], [[-extent, v], [extent, v]]]) {
        const p = project(a[0], scene.floor, a[1]);
        const q = project(b[0], scene.floor, b[1]);
        if (p[2] <= 0 || q[2] <= 0) continue;
        ctx.moveTo(p[0], p[1]);
        ctx.lineTo(q[0], q[1]);
      }
    }
    ctx.stroke();
  }

  // Each bone's shadow straight down on the floor: where the dancer stands, and how high a jump.
  function drawShadows(ctx, project, view) {
    ctx.strokeStyle = 'rgba(0, 0, 0, 0.10)';
    ctx.lineWidth = 3;
    ctx.lineCap = 'round';
    ctx.beginPath();
    view.dances.forEach((dance, i) => {
      const pose = view.poses[i];
      const offset = view.scene.offsets[i];
      for (let p = 0; p < dance.pointCount; p++) {
        const parent = dance.parents[p];
        if (parent < 0) continue;
        const a = project(pose[3 * p] + offset[0], view.scene.floor, pose[3 * p + 2] + offset[2]);
        const b = project(pose[3 * parent] + offset[0], view.scene.floor, pose[3 * parent + 2] + offset[2]);
        if (a[2] <= 0 || b[2] <= 0) continue;
        ctx.moveTo(a[0], a[1]);
        ctx.lineTo(b[0], b[1]);
      }
    });
    ctx.stroke();
  }

  // Draws the dances at time t; returns per dance what it drew (for the test hook).
  function draw(view, t, colours) {
    const canvas = view.stage;
    const ctx = canvas.getContext('2d');
    const width = canvas.width;
    const height = canvas.height;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#fafafa';
    ctx.fillRect(0, 0, width, height);
    const project = OrbitCamera.projector(view.camera, width, height);
    const focal = (0.5 * height) / Math.tan(view.camera.fov / 2);
    drawFloor(ctx, project, view.scene);

    const items = [];
    const drawn = view.dances.map((dance, i) => {
      const pose = view.poses[i];
      const s = MotionData.poseAt(dance, t, pose);
      const offset = view.scene.offsets[i];
      const screen = new Array(dance.pointCount * 3);
      let top = null;
      for (let p = 0; p < dance.pointCount; p++) {
        const q = project(pose[3 * p] + offset[0], pose[3 * p + 1] + offset[1], pose[3 * p + 2] + offset[2]);
        screen[3 * p] = q[0];
        screen[3 * p + 1] = q[1];
        screen[3 * p + 2] = q[2];
        if (q[2] > 0 && (top === null || q[1] < top[1])) top = q;
      }
      let segments = 0;
      for (let p = 0; p < dance.pointCount; p++) {
        const parent = dance.parents[p];
        const a = 3 * p;
        if (screen[a + 2] <= 0) continue;
        const limb = dance.limbs ? dance.limbs[p] : -1;
        const colour = limb >= 0 ? colours[view.data.limb_names[limb]] : NO_LIMB_COLOUR;
        const tip = dance.tips[p] === 1;
        if (!tip) items.push({ kind: 'joint', depth: screen[a + 2], x: screen[a], y: screen[a + 1], colour });
        if (parent < 0) continue;
        const b = 3 * parent;
        if (screen[b + 2] <= 0) continue;
        items.push({
          kind: 'bone', depth: (screen[a + 2] + screen[b + 2]) / 2, tip, colour,
          x0: screen[b], y0: screen[b + 1], x1: screen[a], y1: screen[a + 1],
        });
        segments++;
      }
      if (top !== null) items.push({ kind: 'label', depth: -1, x: top[0], y: top[1] - 14, text: dance.name });
      return { s, pose, screen, segments };
    });

    drawShadows(ctx, project, view);
    // Far things first (the painter's algorithm); labels last, on top.
    items.sort((a, b) => b.depth - a.depth);
    const boneWidth = 0.018 * view.scene.height * focal;
    ctx.lineCap = 'round';
    for (const item of items) {
      if (item.kind === 'bone') {
        ctx.strokeStyle = item.colour;
        ctx.globalAlpha = item.tip ? 0.55 : 1;
        ctx.lineWidth = Math.max((item.tip ? 0.5 : 1) * boneWidth / item.depth, 1);
        ctx.beginPath();
        ctx.moveTo(item.x0, item.y0);
        ctx.lineTo(item.x1, item.y1);
        ctx.stroke();
        ctx.globalAlpha = 1;
      } else if (item.kind === 'joint') {
        ctx.fillStyle = item.colour;
        ctx.beginPath();
        ctx.arc(item.x, item.y, Math.max(0.75 * boneWidth / item.depth, 1.5), 0, 2 * Math.PI);
        ctx.fill();
      } else {
        ctx.fillStyle = '#333';
        ctx.font = `${Math.round(13 * (window.devicePixelRatio || 1))}px system-ui, sans-serif`;
        ctx.textAlign = 'center';
        ctx.fillText(item.text, item.x, item.y);
        ctx.textAlign = 'left';
      }
    }
    return drawn;
  }

  return { draw, gridStep };
})();

if (typeof module === 'object') module.exports = StageRenderer;
