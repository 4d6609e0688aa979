// cellguard's charts of a run, drawn with uPlot (the global `uPlot`, vendored in
// app/report/vendor/uplot). One file for the offline report (report.html embeds it) and the live
// dashboard: every function takes a container element and plain arrays, and returns the uPlot
// instance (call setData on it to append live values).
//
// Every chart has a time axis in seconds with ticks and gridlines, a labelled y axis with its
// unit, a legend that reads the values under the cursor, drag-to-zoom on time (double-click
// resets) and, within one group, a shared cursor and zoom.
(function (root) {
  'use strict';

  // Colours of the monitor's states (perception/safety_state.hpp), by name.
  const STATE_COLOURS = {
    RUN: '#2e9e44',
    HALT: '#d62f2f',
    WAIT_CONFIRM: '#f08c00',
    STOP: '#8b2323',
    FAULT: '#9c36b5',
  };
  // Colours of the event kinds the state chart marks.
  const EVENT_COLOURS = {
    halt: '#d62f2f',
    confirm: '#f08c00',
    press: '#1c7ed6',
    fault: '#9c36b5',
    other: '#555',
  };
  const Y_AXIS_SIZE = 110;  // the same for every chart, so that their time axes line up

  // A number with at most `decimals` (never more than 4) decimals, '-' when there is none.
  function fixed(v, decimals) {
    if (v == null || Number.isNaN(v)) return '-';
    if (!Number.isFinite(v)) return v > 0 ? '∞' : '-∞';
    const s = v.toFixed(Math.max(0, Math.min(4, decimals)));
    return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s;
  }

  // Tick labels with as many decimals as the tick spacing needs (at most 4).
  function tickValues(unit) {
    return (u, splits, axisIdx, space, incr) => {
      const d = Math.max(0, Math.min(4, Math.ceil(-Math.log10(incr || 1) - 1e-9)));
      return splits.map((v) => fixed(v, d) + (unit ? ' ' + unit : ''));
    };
  }

  function pxRatio() {
    return root.devicePixelRatio || 1;
  }

  // Dashed horizontal lines with their labels at the right end: [{value, label, colour}].
  function drawThresholds(u, lines) {
    const ctx = u.ctx;
    const {left, top, width, height} = u.bbox;
    const r = pxRatio();
    ctx.save();
    ctx.font = 11 * r + 'px sans-serif';
    ctx.textAlign = 'right';
    ctx.lineWidth = 1.5 * r;
    for (const l of lines) {
      const y = u.valToPos(l.value, 'y', true);
      if (y < top || y > top + height) continue;
      ctx.strokeStyle = l.colour;
      ctx.fillStyle = l.colour;
      ctx.setLineDash([6 * r, 4 * r]);
      ctx.beginPath();
      ctx.moveTo(left, y);
      ctx.lineTo(left + width, y);
      ctx.stroke();
      // On a light box, so that the label stays legible over the data.
      const w = ctx.measureText(l.label).width;
      ctx.setLineDash([]);
      ctx.fillStyle = 'rgba(255, 255, 255, 0.85)';
      ctx.fillRect(left + width - w - 8 * r, y - 16 * r, w + 6 * r, 13 * r);
      ctx.fillStyle = l.colour;
      ctx.fillText(l.label, left + width - 4 * r, y - 5 * r);
    }
    ctx.restore();
  }

  // Charts that share a cursor and a time zoom.
  function group(name) {
    const members = [];
    let syncing = false;
    return {
      key: name,
      add(u) {
        members.push(u);
      },
      zoomed(u) {
        if (syncing) return;
        syncing = true;
        for (const o of members) {
          if (o !== u) o.setScale('x', {min: u.scales.x.min, max: u.scales.x.max});
        }
        syncing = false;
      },
      members,
    };
  }
  const defaultGroup = group('cellguard');

  // The options every chart shares; `spec`: {title, yLabel, series, range, yValues, ySplits,
  // height, draw, grp}.
  function options(el, spec) {
    const grp = spec.grp || defaultGroup;
    // uPlot takes a key that is present as set: only the ones given.
    const y = {label: spec.yLabel, size: Y_AXIS_SIZE, values: spec.yValues || tickValues('')};
    if (spec.ySplits) y.splits = spec.ySplits;
    y.grid = {show: true, stroke: '#e4e4e4'};
    return {
      title: spec.title,
      width: Math.max(320, el.clientWidth || 900),
      height: spec.height || 220,
      cursor: {sync: {key: grp.key}, drag: {x: true, y: false}},
      scales: {x: {time: false}, y: {range: spec.range}},
      legend: {live: true},
      series: [{label: 'time', value: (u, v) => (v == null ? '-' : fixed(v, 2) + ' s')}].concat(
        spec.series),
      axes: [
        {label: 'time [s]', values: tickValues(''), grid: {show: true, stroke: '#e4e4e4'}},
        y,
      ],
      hooks: {
        draw: spec.draw ? [spec.draw] : [],
        setScale: [
          (u, key) => {
            if (key === 'x') grp.zoomed(u);
          },
        ],
      },
    };
  }

  function make(el, spec, data) {
    const u = new root.uPlot(options(el, spec), data, el);
    (spec.grp || defaultGroup).add(u);
    api.instances.push(u);
    return u;
  }

  // A series of values with a unit, drawn as a line with gaps where a value is null.
  function line(label, unit, colour, decimals) {
    return {
      label: label,
      stroke: colour,
      width: 1.5,
      spanGaps: false,
      points: {show: false},
      value: (u, v) => (v == null ? '-' : fixed(v, decimals) + ' ' + unit),
    };
  }

  // The monitor's state over time as a stepped line over coloured bands, with the events
  // marked as vertical lines. data: {t: [s], state: [index into names], names: [state names],
  // events: [{t, kind: halt|confirm|press|fault|other, label}]}.
  function stateChart(el, data, opts) {
    opts = opts || {};
    const names = data.names;
    const events = data.events || [];
    const draw = (u) => {
      const ctx = u.ctx;
      const {top, height} = u.bbox;
      const r = pxRatio();
      ctx.save();
      ctx.globalAlpha = 0.18;
      const end = u.scales.x.max;
      for (let i = 0; i < data.t.length; ++i) {
        const x0 = u.valToPos(data.t[i], 'x', true);
        const x1 = u.valToPos(i + 1 < data.t.length ? data.t[i + 1] : end, 'x', true);
        ctx.fillStyle = STATE_COLOURS[names[data.state[i]]] || '#888';
        ctx.fillRect(x0, top, Math.max(r, x1 - x0), height);
      }
      ctx.globalAlpha = 1;
      ctx.lineWidth = 1.5 * r;
      ctx.font = 10 * r + 'px sans-serif';
      ctx.textAlign = 'center';
      for (const e of events) {
        const x = u.valToPos(e.t, 'x', true);
        if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
        ctx.strokeStyle = ctx.fillStyle = EVENT_COLOURS[e.kind] || EVENT_COLOURS.other;
        ctx.beginPath();
        ctx.moveTo(x, top + 12 * r);
        ctx.lineTo(x, top + height);
        ctx.stroke();
        ctx.fillText(e.kind[0].toUpperCase(), x, top + 10 * r);
      }
      ctx.restore();
    };
    const state = {
      label: 'state',
      stroke: '#222',
      width: 2,
      points: {show: false},
      paths: root.uPlot.paths.stepped({align: 1}),
      value: (u, v) => (v == null ? '-' : names[v] || '-'),
    };
    const t = data.t.slice();
    const s = data.state.slice();
    // The last state holds to the run's end.
    if (opts.end != null && t.length && opts.end > t[t.length - 1]) {
      t.push(opts.end);
      s.push(s[s.length - 1]);
    }
    return make(
      el,
      {
        title: opts.title || 'State over time (marks: H halt, C confirm, P press, F fault)',
        yLabel: 'state',
        series: [state],
        range: [-0.5, names.length - 0.5],
        ySplits: () => names.map((n, i) => i),
        yValues: (u, splits) => splits.map((v) => names[v] || ''),
        height: opts.height || 200,
        draw: draw,
        grp: opts.group,
      },
      [t, s]);
  }

  // The smallest distance between a change cluster and the robot body, with the edges of Z_r
  // (ω) and Z_d (ω + Δω). data: {t: [s], d: [m, null without a cluster]}; opts: {omega, delta}.
  function distanceChart(el, data, opts) {
    const omega = opts.omega;
    const edge = opts.omega + opts.delta;
    const top = Math.max(1, 1.5 * edge);
    const lines = [
      {value: omega, label: 'ω = ' + fixed(omega, 2) + ' m: edge of Z_r', colour: '#1c7ed6'},
      {value: edge, label: 'ω+Δω = ' + fixed(edge, 2) + ' m: edge of Z_d', colour: '#d62f2f'},
    ];
    return make(
      el,
      {
        title: opts.title || 'Closest change cluster to the robot body',
        yLabel: 'distance [m]',
        series: [line('distance', 'm', '#222', 3)],
        range: [0, top],
        draw: (u) => drawThresholds(u, lines),
        grp: opts.group,
      },
      [data.t, data.d]);
  }

  // Milliseconds per frame against targets. data: {t: [s], ms: [ms or null]}; opts: {title,
  // label, targets: [{value, label}]}.
  function millisecondsChart(el, data, opts) {
    const colours = ['#2e9e44', '#d62f2f', '#f08c00'];
    const lines = (opts.targets || []).map((x, i) => ({
      value: x.value,
      label: x.label,
      colour: colours[i % colours.length],
    }));
    const floor = Math.max(...lines.map((l) => l.value * 1.15), 0.5);
    return make(
      el,
      {
        title: opts.title,
        yLabel: opts.yLabel || 'time [ms]',
        series: [line(opts.label || 'time', 'ms', '#333', 3)],
        range: (u, min, max) => [0, Math.max(floor, (max || 0) * 1.05)],
        draw: (u) => drawThresholds(u, lines),
        grp: opts.group,
      },
      [data.t, data.ms]);
  }

  // The monitor's time per frame with the 1 ms median and 3 ms p99 targets.
  function timingChart(el, data, opts) {
    opts = opts || {};
    return millisecondsChart(el, data, {
      title: opts.title || "Time per frame (the monitor's per-frame path)",
      label: 'per frame',
      yLabel: 'time per frame [ms]',
      targets: [
        {value: 1, label: '1 ms: median target'},
        {value: 3, label: '3 ms: p99 target'},
      ],
      group: opts.group,
    });
  }

  // Live runs: from a frame's arrival to the permit leaving for the robot.
  function latencyChart(el, data, opts) {
    opts = opts || {};
    return millisecondsChart(el, data, {
      title: opts.title || 'Decision latency (frame arrival to permit sent)',
      label: 'latency',
      yLabel: 'latency [ms]',
      targets: opts.targets || [],
      group: opts.group,
    });
  }

  // Zooms every chart of the group to [t0, t1] seconds.
  function zoomTo(t0, t1, grp) {
    const g = grp || defaultGroup;
    if (g.members.length) g.members[0].setScale('x', {min: t0, max: t1});
  }

  // Charts follow their containers' width.
  function fitWidth() {
    for (const u of api.instances) {
      const w = u.root.parentNode ? u.root.parentNode.clientWidth : 0;
      if (w > 0 && Math.abs(w - u.width) > 2) u.setSize({width: w, height: u.height});
    }
  }
  if (root.addEventListener) root.addEventListener('resize', fitWidth);

  const api = {
    stateChart,
    distanceChart,
    timingChart,
    latencyChart,
    millisecondsChart,
    zoomTo,
    group,
    fixed,
    instances: [],
    STATE_COLOURS,
    EVENT_COLOURS,
  };
  root.cellguardCharts = api;
})(typeof window !== 'undefined' ? window : this);
