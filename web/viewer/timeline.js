// The strip under the figures: the song's time axis with its beats and the playhead and, with
// feedback, the per-beat timing offsets (before and after enhancement) and one row of amplitude
// bars per limb. Layout and scales are pure functions (tested with `node --test`); draw() paints
// them on a 2D canvas context.
'use strict';

const Timeline = (() => {
  const AXIS_HEIGHT = 34;
  const OFFSET_HEIGHT = 90;
  const LIMB_HEIGHT = 26;
  const LABEL_WIDTH = 150; // the left margin that holds the row labels
  const OFFSET_RANGE_MS = 150; // offsets beyond ±150 ms are drawn at the edge

  // Rows top to bottom: { kind: 'axis' | 'offsets' | 'limb', y, height, limb? }.
  function layout(feedback) {
    const rows = [{ kind: 'axis', y: 0, height: AXIS_HEIGHT }];
    let y = AXIS_HEIGHT;
    if (feedback) {
      rows.push({ kind: 'offsets', y, height: OFFSET_HEIGHT });
      y += OFFSET_HEIGHT;
      for (const limb of feedback.limbs) {
        rows.push({ kind: 'limb', y, height: LIMB_HEIGHT, limb });
        y += LIMB_HEIGHT;
      }
    }
    return { rows, height: y + 4 };
  }

  // Time (s) <-> x (px) over the plot area [LABEL_WIDTH, width - 8].
  function timeToX(t, duration, width) {
    const span = Math.max(width - LABEL_WIDTH - 8, 1);
    return LABEL_WIDTH + (Math.min(Math.max(t, 0), duration) / duration) * span;
  }
  function xToTime(x, duration, width) {
    const span = Math.max(width - LABEL_WIDTH - 8, 1);
    return Math.min(Math.max(((x - LABEL_WIDTH) / span) * duration, 0), duration);
  }

  // An offset (ms, + = late) -> y inside its row: late below the centre line, early above,
  // clamped to the row (`clamped` says it was beyond the range).
  function offsetToY(ms, row) {
    const half = row.height / 2 - 6;
    const clamped = Math.abs(ms) > OFFSET_RANGE_MS;
    const v = Math.max(-OFFSET_RANGE_MS, Math.min(OFFSET_RANGE_MS, ms));
    return { y: row.y + row.height / 2 + (v / OFFSET_RANGE_MS) * half, clamped };
  }

  // An amplitude ratio (enhanced / input) -> a bar from the row's centre line: up for > 1 (the
  // enhancement moves that limb more: extend it), down for < 1, length by log ratio so that x1.5
  // and x(1/1.5) are equally long; x1.5 or more (1/1.5 or less) fills the half row, since the
  // corrections worth showing a dancer are tens of percent.
  const FULL_RATIO = 1.5;
  function ratioBar(ratio, row) {
    const half = row.height / 2 - 2;
    const centre = row.y + row.height / 2;
    const v = Math.max(-1, Math.min(1, Math.log(ratio) / Math.log(FULL_RATIO)));
    const length = Math.abs(v) * half;
    return v >= 0 ? { y: centre - length, height: length } : { y: centre, height: length };
  }

  // "+21 %" for a ratio of 1.21, "-3 %" for 0.97.
  function ratioLabel(ratio) {
    if (ratio === null) return 'n/a';
    const percent = Math.round(100 * (ratio - 1));
    return `${percent > 0 ? '+' : ''}${percent} %`;
  }

  // Seconds between axis labels: the smallest of 1, 2, 5, 10, 20, 30, 60 that leaves at least
  // 60 px between labels.
  function tickStep(duration, width) {
    const span = Math.max(width - LABEL_WIDTH - 8, 1);
    for (const step of [1, 2, 5, 10, 20, 30, 60]) if ((step / duration) * span >= 60) return step;
    return 120;
  }

  function draw(ctx, width, state) {
    const { duration, beats, feedback, time, colours } = state;
    const { rows, height } = layout(feedback);
    ctx.clearRect(0, 0, width, height);
    ctx.font = '12px system-ui, sans-serif';
    ctx.textBaseline = 'middle';
    const x = (t) => timeToX(t, duration, width);

    if (feedback) {
      ctx.fillStyle = 'rgba(209, 73, 91, 0.12)';
      for (const p of feedback.worst_passages) ctx.fillRect(x(p.start_s), 0, Math.max(x(p.end_s) - x(p.start_s), 1), height);
    }
    for (const row of rows) {
      if (row.kind === 'axis') drawAxis(ctx, row, width, duration, beats, x);
      if (row.kind === 'offsets') drawOffsets(ctx, row, width, feedback.beats, x);
      if (row.kind === 'limb') drawLimb(ctx, row, width, row.limb, x, colours[row.limb.limb] || '#888');
    }
    ctx.strokeStyle = '#d1495b';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(x(time), 0);
    ctx.lineTo(x(time), height);
    ctx.stroke();
    return height;
  }

  function drawAxis(ctx, row, width, duration, beats, x) {
    ctx.fillStyle = '#444';
    ctx.fillText(beats.length ? `beats (${beats.length})` : 'time', 8, row.y + row.height / 2);
    ctx.strokeStyle = '#999';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(x(0), row.y + row.height - 8);
    ctx.lineTo(x(duration), row.y + row.height - 8);
    ctx.stroke();
    const step = tickStep(duration, width);
    ctx.fillStyle = '#666';
    ctx.textAlign = 'center';
    for (let t = 0; t <= duration + 1e-9; t += step) ctx.fillText(`${t}s`, x(t), row.y + 9);
    ctx.textAlign = 'left';
    ctx.strokeStyle = '#2e4057';
    ctx.beginPath();
    for (const b of beats) {
      ctx.moveTo(x(b), row.y + 16);
      ctx.lineTo(x(b), row.y + row.height - 4);
    }
    ctx.stroke();
  }

  function drawOffsets(ctx, row, width, beats, x) {
    ctx.fillStyle = '#444';
    ctx.fillText('timing (ms)', 8, row.y + 12);
    ctx.fillStyle = '#888';
    ctx.fillText(`early -${OFFSET_RANGE_MS}`, 8, row.y + 30);
    ctx.fillText(`late +${OFFSET_RANGE_MS}`, 8, row.y + row.height - 12);
    const zero = row.y + row.height / 2;
    ctx.strokeStyle = '#bbb';
    ctx.lineWidth = 1;
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    ctx.moveTo(x(0), zero);
    ctx.lineTo(width - 8, zero);
    ctx.stroke();
    ctx.setLineDash([]);
    for (const b of beats) {
      const bx = x(b.time_s);
      const before = b.offset_ms_before === null ? null : offsetToY(b.offset_ms_before, row);
      const after = b.offset_ms_after === null ? null : offsetToY(b.offset_ms_after, row);
      if (before && after) {
        ctx.strokeStyle = '#ccc';
        ctx.beginPath();
        ctx.moveTo(bx, before.y);
        ctx.lineTo(bx, after.y);
        ctx.stroke();
      }
      if (before) {
        ctx.strokeStyle = '#777';
        ctx.beginPath();
        ctx.arc(bx, before.y, 3.5, 0, 2 * Math.PI);
        ctx.stroke();
      }
      if (after) {
        ctx.fillStyle = after.clamped ? '#d1495b' : '#00798c';
        ctx.beginPath();
        ctx.arc(bx, after.y, 3.5, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
  }

  function drawLimb(ctx, row, width, limb, x, colour) {
    ctx.fillStyle = '#444';
    ctx.fillText(`${limb.label} ${ratioLabel(limb.ratio)}`, 8, row.y + row.height / 2);
    ctx.strokeStyle = '#ddd';
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(x(0), row.y + row.height / 2);
    ctx.lineTo(width - 8, row.y + row.height / 2);
    ctx.stroke();
    ctx.fillStyle = colour;
    for (const interval of limb.intervals) {
      if (interval.ratio === null) continue;
      const bar = ratioBar(interval.ratio, row);
      const x0 = x(interval.start_s);
      ctx.fillRect(x0 + 0.5, bar.y, Math.max(x(interval.end_s) - x0 - 1, 1), Math.max(bar.height, 1));
    }
  }

  return { layout, timeToX, xToTime, offsetToY, ratioBar, ratioLabel, tickStep, draw, LABEL_WIDTH, OFFSET_RANGE_MS, FULL_RATIO };
})();

if (typeof module === 'object') module.exports = Timeline;
