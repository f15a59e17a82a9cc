// The page's test hook: opened as page.html#test=seek:1.5,2.0 it seeks to each time, draws, and
// writes what it drew into <pre id="test-result"> as JSON — the pose of every dance (file units,
// before the side-by-side shift), where each point landed on the canvas, the script errors, and
// the state of the audio element — for tests/view/browser_test.cpp to read from
// `chromium --headless --dump-dom`. Without #test= it does nothing.
'use strict';

const TestHook = (() => {
  // "#test=seek:1.5,2.0" -> [1.5, 2.0]; null when the page is not under test.
  function parseHash(hash) {
    const m = /^#test=seek:([-0-9.,e]*)$/.exec(hash);
    if (!m) return null;
    return m[1].split(',').filter((v) => v !== '').map(Number);
  }

  // Resolves once the audio element knows the song's length, or failed, or after `ms`.
  function audioSettled(audio, ms) {
    return new Promise((resolve) => {
      if (audio.readyState >= 1 || audio.error) return resolve();
      const done = () => resolve();
      audio.addEventListener('loadedmetadata', done, { once: true });
      audio.addEventListener('error', done, { once: true });
      setTimeout(done, ms);
    });
  }

  async function run(times) {
    const result = { errors: PageErrors.list, done: false };
    try {
      const view = await window.danceproView.ready;
      result.first_frame_ms = view.firstFrameMs;
      result.duration_s = view.data.duration_s;
      result.dances = view.dances.map((d, i) => ({
        name: d.name, frames: d.frames, frame_time: d.frame_time, points: d.pointCount, scale: d.scale,
        offset: view.scene.offsets[i],
      }));
      result.seeks = times.map((t) => {
        PlaybackClock.seek(view.clock, t);
        const clock = Viewer.drawNow(view);
        return {
          time: t, clock,
          dances: view.lastDrawn.map((d) => ({ s: d.s, pose: Array.from(d.pose), screen: d.screen, segments: d.segments })),
        };
      });
      result.timeline = {
        rows: Timeline.layout(view.data.feedback).rows.map((r) => r.kind),
        height: view.timeline.height,
        beats: view.data.beats.length,
      };
      result.feedback_shown = !document.getElementById('feedback').hidden;
      const audio = document.getElementById('song');
      if (view.data.song) await audioSettled(audio, 5000);
      result.audio = {
        present: Boolean(view.data.song),
        src_prefix: audio.src.slice(0, audio.src.indexOf(',') + 1),
        src_length: audio.src.length,
        expected_duration_s: view.data.song ? view.data.song.duration_s : null,
        duration_s: Number.isFinite(audio.duration) ? audio.duration : null,
        ready_state: audio.readyState,
        error: audio.error ? audio.error.code : null,
      };
    } catch (e) {
      PageErrors.add(e && e.stack ? e.stack : e);
    }
    result.done = true;
    document.getElementById('test-result').textContent = JSON.stringify(result);
  }

  if (typeof window !== 'undefined') {
    const times = parseHash(window.location.hash);
    if (times) run(times);
  }
  return { parseHash };
})();

if (typeof module === 'object') module.exports = TestHook;
