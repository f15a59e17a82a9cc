// node --test: the page's clock (playback_clock.js), against a fake audio element and time.
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const PlaybackClock = require('../playback_clock.js');

function fakeTime() {
  const clock = { ms: 0 };
  clock.now = () => clock.ms;
  return clock;
}

function fakeAudio(duration) {
  return {
    duration, currentTime: 0, paused: true, ended: false, playbackRate: 1,
    play() { this.paused = false; return Promise.resolve(); },
    pause() { this.paused = true; },
  };
}

test('without a song it runs on the monotonic clock at its rate', () => {
  const now = fakeTime();
  const clock = PlaybackClock.create(10, now.now, null);
  PlaybackClock.setRate(clock, 0.5);
  PlaybackClock.play(clock);
  now.ms = 2000;
  assert.equal(PlaybackClock.time(clock), 1);
});

test('with a song the audio element is the clock', () => {
  const now = fakeTime();
  const audio = fakeAudio(20);
  const clock = PlaybackClock.create(10, now.now, audio);
  PlaybackClock.play(clock);
  assert.equal(audio.paused, false);
  audio.currentTime = 3.25;
  now.ms = 9999; // the system clock says otherwise; the audio wins
  assert.equal(PlaybackClock.time(clock), 3.25);
});

test('past the end of a short song the monotonic clock takes over', () => {
  const now = fakeTime();
  const audio = fakeAudio(2);
  const clock = PlaybackClock.create(10, now.now, audio);
  PlaybackClock.play(clock);
  audio.currentTime = 2;
  PlaybackClock.time(clock);
  audio.ended = true;
  audio.paused = true;
  now.ms = 1500;
  assert.equal(PlaybackClock.time(clock), 3.5);
});

test('it stops at the end of the page and plays again from the start', () => {
  const now = fakeTime();
  const clock = PlaybackClock.create(1, now.now, null);
  PlaybackClock.play(clock);
  now.ms = 5000;
  assert.equal(PlaybackClock.time(clock), 1);
  assert.equal(clock.playing, false);
  PlaybackClock.play(clock);
  assert.equal(PlaybackClock.time(clock), 0);
});

test('seek moves the song and clamps to the page', () => {
  const now = fakeTime();
  const audio = fakeAudio(20);
  const clock = PlaybackClock.create(10, now.now, audio);
  PlaybackClock.seek(clock, 4.5);
  assert.equal(audio.currentTime, 4.5);
  assert.equal(PlaybackClock.time(clock), 4.5);
  PlaybackClock.seek(clock, 50);
  assert.equal(PlaybackClock.time(clock), 10);
  PlaybackClock.seek(clock, -3);
  assert.equal(PlaybackClock.time(clock), 0);
});

test('a song whose length is not known yet leaves the monotonic clock in charge', () => {
  const now = fakeTime();
  const audio = fakeAudio(NaN);
  const clock = PlaybackClock.create(10, now.now, audio);
  PlaybackClock.play(clock);
  assert.equal(audio.paused, true);
  now.ms = 1000;
  audio.duration = 20; // the metadata arrives: the song takes over at the clock's time
  assert.equal(PlaybackClock.time(clock), 1);
  assert.equal(audio.paused, false);
  assert.equal(audio.currentTime, 1);
});
