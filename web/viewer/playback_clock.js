// The one clock every dance on the page plays against, in seconds of song time.
//
// With a song, the audio element is the clock while it plays: its currentTime is what the
// listener hears, so the figures follow the music even when the browser stalls or the audio
// device drifts from the system clock. Without a song, before the song can play, or past its end
// (a dance longer than its song), a monotonic clock (`now`, milliseconds) runs on from the last
// time the audio gave. Pure logic: `media` is anything with currentTime, duration, paused, ended,
// playbackRate, play() and pause(); `now` is performance.now in the page and a fake in the tests.
'use strict';

const PlaybackClock = (() => {
  function create(duration, now, media) {
    return {
      duration, now, media: media || null,
      playing: false, rate: 1, baseTime: 0, baseNow: now(),
      mediaAsked: false, // play() was asked of the media since the last start, pause or seek
    };
  }

  // Whether the song covers time t (it has loaded far enough to know its length, and t is
  // before its end).
  function songCovers(clock, t) {
    const m = clock.media;
    return m !== null && Number.isFinite(m.duration) && t < m.duration;
  }

  function startMedia(clock, t) {
    const m = clock.media;
    clock.mediaAsked = true;
    m.playbackRate = clock.rate;
    m.currentTime = t;
    const started = m.play();
    // A browser may refuse to start audio without a user gesture; the monotonic clock then runs.
    if (started && typeof started.catch === 'function') started.catch(() => {});
  }

  function stopMedia(clock) {
    clock.mediaAsked = false;
    if (clock.media !== null && !clock.media.paused) clock.media.pause();
  }

  function time(clock) {
    if (!clock.playing) return clock.baseTime;
    const m = clock.media;
    if (m !== null && !m.paused && !m.ended) {
      // The audio is the clock; the monotonic clock is re-based on it so that it takes over
      // seamlessly when the song ends.
      clock.baseTime = Math.min(m.currentTime, clock.duration);
      clock.baseNow = clock.now();
    } else {
      const t = clock.baseTime + ((clock.now() - clock.baseNow) / 1000) * clock.rate;
      clock.baseNow = clock.now();
      clock.baseTime = Math.min(t, clock.duration);
      if (!clock.mediaAsked && songCovers(clock, clock.baseTime)) startMedia(clock, clock.baseTime);
    }
    if (clock.baseTime >= clock.duration) {
      clock.playing = false; // the end of the page: stop there
      stopMedia(clock);
    }
    return clock.baseTime;
  }

  function play(clock) {
    if (clock.playing) return;
    if (clock.baseTime >= clock.duration) clock.baseTime = 0; // play again from the start
    clock.playing = true;
    clock.baseNow = clock.now();
    if (songCovers(clock, clock.baseTime)) startMedia(clock, clock.baseTime);
  }

  function pause(clock) {
    if (!clock.playing) return;
    time(clock);
    clock.playing = false;
    stopMedia(clock);
  }

  function seek(clock, t) {
    clock.baseTime = Math.min(Math.max(t, 0), clock.duration);
    clock.baseNow = clock.now();
    const m = clock.media;
    if (m === null) return;
    if (songCovers(clock, clock.baseTime)) {
      m.currentTime = clock.baseTime;
      if (clock.playing && m.paused) startMedia(clock, clock.baseTime);
    } else {
      stopMedia(clock); // past the song: silence, the monotonic clock runs on
    }
  }

  function setRate(clock, rate) {
    time(clock);
    clock.rate = rate;
    if (clock.media !== null) clock.media.playbackRate = rate;
  }

  return { create, time, play, pause, seek, setRate };
})();

if (typeof module === 'object') module.exports = PlaybackClock;
