// The `view` page: reads the data block the tool filled in, decodes the dances, and plays them
// side by side against one clock (playback_clock.js), drawn on a canvas of our own
// (stage_renderer.js), with the timeline (timeline.js) under them. window.danceproView is the
// page's handle for the test hook and the open-time bench.
'use strict';

const Viewer = (() => {
  // Limb colours, shared by the figures, the legend and the amplitude bars; left warm, right cool.
  const LIMB_COLOURS = {
    left_arm: '#d1495b', right_arm: '#00798c', left_leg: '#edae49', right_leg: '#66a182', spine_head: '#4a4e69',
  };
  const SPEEDS = [0.25, 0.5, 0.75, 1, 1.25, 1.5, 2];

  const $ = (id) => document.getElementById(id);

  function readData() {
    const block = $('dance-data');
    if (!block || !block.textContent.trim()) throw new Error('the page holds no dance data');
    const data = JSON.parse(block.textContent);
    if (data.schema !== 'dancepro.view' || data.version !== 1) {
      throw new Error(`unsupported data block ${data.schema} v${data.version}`);
    }
    return data;
  }

  // Everything the scene needs that does not change with time: boxes, offsets, floor, extents.
  function buildScene(dances) {
    const boxes = dances.map((d) => d.box);
    const floor = Math.min(...boxes.map((b) => b.min[1]));
    const height = Math.max(...boxes.map((b) => b.max[1] - floor), 1e-6);
    const offsets = MotionData.sideBySide(boxes, 0.35 * height);
    let halfWidth = 0;
    let halfDepth = 0;
    boxes.forEach((b, i) => {
      halfWidth = Math.max(halfWidth, Math.abs(b.min[0] + offsets[i][0]), Math.abs(b.max[0] + offsets[i][0]));
      halfDepth = Math.max(halfDepth, Math.abs(b.min[2] + offsets[i][2]), Math.abs(b.max[2] + offsets[i][2]));
    });
    const target = [0, floor + 0.5 * height, 0];
    const radius = Math.hypot(halfWidth, halfDepth, height / 2);
    return { boxes, floor, height, offsets, halfWidth, halfDepth, half: Math.max(halfWidth, halfDepth), target, radius };
  }

  // The camera in front of the row of dancers, at the distance where the row's width and the
  // figures' height fill the stage with a margin (the stage's aspect decides which one binds).
  function resetCamera(view) {
    const { target, height, halfWidth, halfDepth } = view.scene;
    const camera = OrbitCamera.create(target, 0);
    const aspect = view.stage.width / Math.max(view.stage.height, 1);
    const tan = Math.tan(camera.fov / 2);
    const fit = Math.max(height / 2 / tan, halfWidth / (tan * aspect));
    camera.distance = 1.15 * fit + halfDepth;
    view.camera = camera;
  }

  function drawTimeline(view, t) {
    const canvas = view.timeline;
    const dpr = window.devicePixelRatio || 1;
    const cssWidth = canvas.clientWidth || 800;
    const { height } = Timeline.layout(view.data.feedback);
    if (canvas.width !== Math.round(cssWidth * dpr) || canvas.height !== Math.round(height * dpr)) {
      canvas.width = Math.round(cssWidth * dpr);
      canvas.height = Math.round(height * dpr);
      canvas.style.height = `${height}px`;
    }
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    Timeline.draw(ctx, cssWidth, {
      duration: view.data.duration_s, beats: view.data.beats, feedback: view.data.feedback, time: t,
      colours: LIMB_COLOURS,
    });
  }

  function formatTime(t) {
    return t.toFixed(2);
  }

  // Draws everything at the clock's time now; the result is what the stage renderer drew.
  function drawNow(view) {
    const t = PlaybackClock.time(view.clock);
    view.lastDrawn = StageRenderer.draw(view, t, LIMB_COLOURS);
    drawTimeline(view, t);
    $('clock').textContent = `${formatTime(t)} / ${formatTime(view.data.duration_s)} s`;
    if (!view.scrubbing) $('scrub').value = String(t);
    $('play').textContent = view.clock.playing ? 'Pause' : 'Play';
    if (view.firstFrameMs === null) view.firstFrameMs = performance.now();
    return t;
  }

  // Redraws on the next animation frame, and keeps doing so while playing.
  function requestDraw(view) {
    if (view.frameRequested) return;
    view.frameRequested = true;
    requestAnimationFrame(() => {
      view.frameRequested = false;
      drawNow(view);
      if (view.clock.playing) requestDraw(view);
    });
  }

  function sizeStage(view) {
    const dpr = window.devicePixelRatio || 1;
    const canvas = view.stage;
    canvas.width = Math.max(Math.round(canvas.clientWidth * dpr), 1);
    canvas.height = Math.max(Math.round(canvas.clientHeight * dpr), 1);
  }

  function bindControls(view) {
    const { clock, stage } = view;
    $('play').addEventListener('click', () => {
      if (clock.playing) PlaybackClock.pause(clock);
      else PlaybackClock.play(clock);
      requestDraw(view);
    });
    const scrub = $('scrub');
    scrub.max = String(view.data.duration_s);
    scrub.addEventListener('input', () => {
      view.scrubbing = true;
      PlaybackClock.seek(clock, Number(scrub.value));
      requestDraw(view);
    });
    scrub.addEventListener('change', () => { view.scrubbing = false; });
    const speed = $('speed');
    for (const s of SPEEDS) {
      const option = document.createElement('option');
      option.value = String(s);
      option.textContent = `${s}x`;
      option.selected = s === 1;
      speed.appendChild(option);
    }
    speed.addEventListener('change', () => PlaybackClock.setRate(clock, Number(speed.value)));
    $('reset-view').addEventListener('click', () => { resetCamera(view); requestDraw(view); });

    let drag = null;
    stage.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY }; stage.setPointerCapture(e.pointerId); });
    stage.addEventListener('pointermove', (e) => {
      if (!drag) return;
      OrbitCamera.orbit(view.camera, e.clientX - drag.x, e.clientY - drag.y);
      drag = { x: e.clientX, y: e.clientY };
      requestDraw(view);
    });
    stage.addEventListener('pointerup', () => { drag = null; });
    stage.addEventListener('wheel', (e) => {
      e.preventDefault();
      const r = view.scene.radius;
      OrbitCamera.zoom(view.camera, Math.sign(e.deltaY), 0.2 * r, 20 * r);
      requestDraw(view);
    }, { passive: false });
    stage.addEventListener('dblclick', () => { resetCamera(view); requestDraw(view); });

    const timeline = view.timeline;
    const seekAt = (e) => {
      const rect = timeline.getBoundingClientRect();
      PlaybackClock.seek(clock, Timeline.xToTime(e.clientX - rect.left, view.data.duration_s, rect.width));
      requestDraw(view);
    };
    timeline.addEventListener('pointerdown', (e) => { seekAt(e); timeline.setPointerCapture(e.pointerId); });
    timeline.addEventListener('pointermove', (e) => { if (e.buttons) seekAt(e); });

    // Space plays and pauses; the arrows step by the finest frame of the page.
    const step = Math.min(...view.dances.map((d) => d.frame_time));
    document.addEventListener('keydown', (e) => {
      // A focused control keeps its own keys (space on a button presses that button).
      if (e.target instanceof Element && e.target.closest('button, input, select')) return;
      if (e.key === ' ') {
        e.preventDefault();
        $('play').click();
      } else if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
        PlaybackClock.pause(clock);
        PlaybackClock.seek(clock, PlaybackClock.time(clock) + (e.key === 'ArrowLeft' ? -step : step));
        requestDraw(view);
      }
    });
    window.addEventListener('resize', () => { sizeStage(view); requestDraw(view); });
    if (view.audio) view.audio.addEventListener('ended', () => requestDraw(view));
  }

  function percent(v) {
    return v === null ? 'n/a' : `${Math.round(100 * v)} %`;
  }
  function ms(v) {
    return v === null ? 'n/a' : `${v.toFixed(1)} ms`;
  }

  // The legend and, with feedback, its summary in words.
  function describe(view) {
    const { data } = view;
    const legend = $('legend');
    for (const name of data.limb_names) {
      const item = document.createElement('span');
      item.className = 'limb';
      item.style.setProperty('--limb', LIMB_COLOURS[name]);
      item.textContent = name.replace('_', ' ');
      legend.appendChild(item);
    }
    const parts = [data.dances.map((d) => `${d.name} (${d.frames} frames at ${(1 / d.frame_time).toFixed(2)} fps)`).join(', ')];
    if (data.song) parts.push(`song ${data.song.name} (${data.song.encoding})`);
    if (data.tempo_bpm) parts.push(`${data.tempo_bpm.toFixed(1)} BPM`);
    $('subtitle').textContent = parts.join(' · ');
    const fb = data.feedback;
    if (!fb) return;
    const summary = $('feedback');
    summary.hidden = false;
    // Built from nodes, not HTML text: labels come from a file.
    const table = el('table');
    const head = el('tr');
    for (const h of ['timing', 'mean |offset|', 'within ±50 ms']) head.appendChild(el('th', h));
    table.appendChild(head);
    for (const [when, s] of [['before', fb.summary.before], ['after', fb.summary.after]]) {
      const row = el('tr');
      row.append(el('th', when), el('td', ms(s.mean_abs_ms)), el('td', percent(s.within_50ms)));
      table.appendChild(row);
    }
    const worst = fb.worst_passages.map((p) => `${p.start_s.toFixed(1)}–${p.end_s.toFixed(1)} s (${p.mean_abs_offset_ms.toFixed(0)} ms)`);
    const limbs = fb.limbs.map((l) => `${l.label} ${Timeline.ratioLabel(l.ratio)}`);
    summary.append(table, el('p', `worst passages: ${worst.length ? worst.join(', ') : 'none'}`),
      el('p', `amplitude, enhanced / input: ${limbs.length ? limbs.join(', ') : 'n/a'}`));
  }

  function el(tag, text) {
    const node = document.createElement(tag);
    if (text !== undefined) node.textContent = text;
    return node;
  }

  // performance.mark()s of the opening steps, for bench/view_open_time.mjs.
  const mark = (name) => performance.mark(`dancepro:${name}`);

  async function start() {
    mark('start');
    const data = readData();
    mark('data-parsed');
    document.title = `dancepro view: ${data.dances.map((d) => d.name).join(' | ')}`;
    // The song first, before anything waits: a media element that starts loading while the page
    // loads holds the page's load event until it knows the song's length.
    const audio = $('song');
    if (data.song) audio.src = data.song.src;
    mark('song-set');
    // The first frame from the data block's plain numbers, at once; then the whole dances.
    const firstFrames = data.dances.map(MotionData.firstFrameDance);
    const view = {
      data, dances: firstFrames, audio: data.song ? audio : null,
      stage: $('stage'), timeline: $('timeline'),
      poses: firstFrames.map((d) => new Float64Array(d.pointCount * 3)),
      scene: buildScene(firstFrames), camera: null,
      clock: PlaybackClock.create(data.duration_s, () => performance.now(), data.song ? audio : null),
      frameRequested: false, scrubbing: false, firstFrameMs: null, lastDrawn: null,
    };
    sizeStage(view);
    resetCamera(view);
    describe(view);
    drawNow(view);
    mark('first-frame');
    view.dances = await Promise.all(data.dances.map(MotionData.decodeDance));
    mark('dances-decoded');
    bindControls(view);
    drawNow(view);
    return view;
  }

  return { start, drawNow, LIMB_COLOURS };
})();

// The handle the test hook and the bench use: `ready` resolves to the view once the dances are
// unpacked and the controls work; view.firstFrameMs says when the first frame was drawn.
window.danceproView = { ready: Viewer.start() };
window.danceproView.ready.catch((e) => PageErrors.add(e && e.stack ? e.stack : e));
