// cellguard's live dashboard (docs/operator-ui.md): reads the monitor's snapshots from the
// WebSocket /ws and shows them; its one control is STOP (POST /stop, or {"type":"stop"} on the
// WebSocket when the POST fails). GO and CONFIRM are shown, never sent: only the table's
// buttons, with ENABLE, can make the robot move.
(function (root) {
  'use strict';

  const HISTORY_S = 300;        // the plots' window [s]
  const CHART_PERIOD_MS = 250;  // the plots are redrawn at most this often
  const RECEIVED_KEPT = 5000;   // receive times kept for tests (window.cellguardDashboard)

  const $ = (id) => document.getElementById(id);
  const charts = root.cellguardCharts;
  const fixed = charts.fixed;

  const dash = {
    cell: null,
    frame: null,
    received: [],  // {seq, frame, time, state, at: Date.now() when it arrived}
    stops: [],     // {at, via, ok}
    events: 0,
    socket: null,
  };
  root.cellguardDashboard = dash;

  const plot = {t: [], d: [], ms: [], distance: null, latency: null, dirty: false, last: 0,
                title: ''};

  function trimPlot() {
    const t0 = plot.t.length ? plot.t[plot.t.length - 1] - HISTORY_S : 0;
    let k = 0;
    while (k < plot.t.length && plot.t[k] < t0) ++k;
    if (k) {
      plot.t.splice(0, k);
      plot.d.splice(0, k);
      plot.ms.splice(0, k);
    }
  }

  function makeCharts() {
    const cell = dash.cell;
    if (plot.distance) return;
    plot.distance = charts.distanceChart($('chart-distance'), {t: plot.t, d: plot.d},
      {omega: cell.robot_margin, delta: cell.danger_margin, height: 200,
       title: 'Closest change to the robot (' + (plot.title || 'last ' + HISTORY_S / 60 + ' min') + ')'});
    plot.latency = charts.latencyChart($('chart-latency'), {t: plot.t, ms: plot.ms},
      {title: 'Decision latency: frame arrival to permit sent', height: 200});
  }

  function redrawCharts(force) {
    const now = Date.now();
    if (!plot.distance || (!force && (!plot.dirty || now - plot.last < CHART_PERIOD_MS))) return;
    plot.last = now;
    plot.dirty = false;
    plot.distance.setData([plot.t, plot.d]);
    plot.latency.setData([plot.t, plot.ms]);
  }

  function onCell(m) {
    dash.cell = m;
    $('cell-name').textContent = m.name || '';
    const shown = m.buttons.filter((b) => b.kind !== 'stop').map((b) => b.name.toUpperCase());
    $('table-buttons').textContent = shown.length ? shown.join(', ') : 'none';
    makeCharts();
  }

  function onHistory(m) {
    plot.t = m.t.slice();
    plot.d = m.distance.slice();
    plot.ms = m.latency.slice();
    plot.dirty = true;
    redrawCharts(true);
  }

  function eventKind(e) {
    if (e.to === 'FAULT') return 'fault';
    if (e.reason === 'button') return 'press';
    if (e.to === 'WAIT_CONFIRM' && e.from !== e.to) return 'confirm';
    if ((e.to === 'HALT' || e.to === 'STOP') && e.from !== e.to) return 'halt';
    return 'other';
  }

  function addEvents(events) {
    const body = $('events').tBodies[0];
    for (const e of events) {
      const tr = document.createElement('tr');
      const kind = eventKind(e);
      tr.dataset.kind = kind;
      tr.style.borderLeftColor = charts.EVENT_COLOURS[kind];
      const what = e.from === e.to ? e.reason : e.from + ' → ' + e.to + ' (' + e.reason + ')';
      for (const text of [fixed(e.time, 2) + ' s', String(e.frame), what, e.detail]) {
        const td = document.createElement('td');
        td.textContent = text;
        tr.appendChild(td);
      }
      body.insertBefore(tr, body.firstChild);
      ++dash.events;
    }
    while (body.rows.length > 500) body.deleteRow(body.rows.length - 1);
  }

  function linkLine(h, role) {
    const li = document.createElement('li');
    li.className = h.connected ? 'up' : 'down';
    li.textContent = role + ' ' + (h.name || '-') + ': ' + (h.connected ? 'ok' : 'DOWN') + ', ' +
                     fixed(h.rate_hz, 0) + ' Hz' + (h.detail ? ' (' + h.detail + ')' : '');
    return li;
  }

  function showFigures(f) {
    const state = $('state');
    state.textContent = f.learning ? f.state + ' (learning)' : f.state;
    state.className = 'state ' + f.state;
    state.style.background = charts.STATE_COLOURS[f.state] || '#555';
    $('reasons').textContent = f.reasons.length ? f.reasons.join(', ') : 'the robot may move';
    $('distance').textContent = f.min_distance == null ? '-' : fixed(f.min_distance, 3) + ' m';
    $('speed').textContent = fixed(100 * f.speed_fraction, 0) + ' %';
    $('fps').textContent = fixed(f.fps, 1);
    $('latency').textContent = f.latency_ms == null ? 'offline' :
      fixed(f.latency_ms, 1) + ' ms (p50 ' + fixed(f.latency_p50_ms, 1) + ', p99 ' +
      fixed(f.latency_p99_ms, 1) + ')';
    $('frame').textContent = f.frame + ' at ' + fixed(f.time, 2) + ' s';
    const links = $('links');
    links.textContent = '';
    if (f.camera.name) links.appendChild(linkLine(f.camera, 'camera'));
    for (const h of f.links) links.appendChild(linkLine(h, 'robot'));
    if (!links.children.length) links.textContent = 'offline (a recording)';
  }

  let drawPending = false;
  function onFrame(f) {
    dash.received.push({seq: f.seq, frame: f.frame, time: f.time, state: f.state, at: Date.now(),
                        sent: f.sent_ms, published: f.published_ms});
    if (dash.received.length > RECEIVED_KEPT) dash.received.splice(0, dash.received.length - RECEIVED_KEPT);
    dash.frame = f;
    showFigures(f);
    addEvents(f.events);
    plot.t.push(f.time);
    plot.d.push(f.min_distance);
    plot.ms.push(f.latency_ms);
    trimPlot();
    plot.dirty = true;
    drawSoon();
  }

  // The canvas is drawn once per animation frame, with the newest snapshot.
  function drawSoon() {
    if (drawPending || !dash.cell) return;
    drawPending = true;
    root.requestAnimationFrame(() => {
      drawPending = false;
      const d = root.cellguardTopView.decode(dash.cell, dash.frame);
      const canvas = $('topview');
      const s = Math.max(1, Math.floor(Math.min(720, canvas.parentNode.clientWidth) / d.grid.width));
      root.cellguardTopView.draw(canvas, dash.cell, dash.frame, d, s);
      redrawCharts(false);
    });
  }

  function connect() {
    const ws = new WebSocket((location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws');
    dash.socket = ws;
    ws.onopen = () => { $('connection').textContent = 'connected'; $('connection').className = 'up'; };
    ws.onmessage = (ev) => {
      const m = JSON.parse(ev.data);
      if (m.type === 'cell') onCell(m);
      else if (m.type === 'history') onHistory(m);
      else if (m.type === 'frame') {
        onFrame(m);
        // Ready for the next one: the server sends a frame per ack, so none queue up here.
        ws.send('{"type":"ack"}');
      }
    };
    ws.onclose = () => {
      $('connection').textContent = 'disconnected: reconnecting';
      $('connection').className = 'down';
      dash.socket = null;
      setTimeout(connect, 1000);
    };
  }

  // STOP: the POST first; the WebSocket when the POST fails (both reach the same monitor).
  async function stop() {
    const at = Date.now();
    let ok = false;
    try {
      const r = await fetch('/stop', {method: 'POST', credentials: 'same-origin', cache: 'no-store'});
      ok = r.ok;
    } catch (e) {
      ok = false;
    }
    let via = 'POST /stop';
    if (!ok && dash.socket && dash.socket.readyState === WebSocket.OPEN) {
      dash.socket.send(JSON.stringify({type: 'stop'}));
      ok = true;
      via = 'WebSocket';
    }
    dash.stops.push({at, via, ok});
    $('stop-result').textContent = ok ? 'STOP sent (' + via + ')' : 'STOP could not be sent: press the STOP button on the table';
    $('stop-result').className = ok ? 'up' : 'down';
  }
  dash.stop = stop;

  // The replay of a recorded run (`cellguard process --serve`): every kept snapshot at once,
  // a time slider, play / pause; no STOP (there is no robot).
  async function replay() {
    $('control').hidden = true;
    $('connection').textContent = 'replay of a recorded run';
    const doc = await (await fetch('/recording.json', {cache: 'no-store'})).json();
    const frames = doc.frames;
    if (!doc.cell || !frames.length) {
      $('reasons').textContent = 'the run has no snapshots';
      return;
    }
    plot.title = 'whole run';
    onCell(doc.cell);
    plot.t = frames.map((f) => f.time);
    plot.d = frames.map((f) => f.min_distance);
    plot.ms = frames.map((f) => f.latency_ms);
    plot.dirty = true;
    redrawCharts(true);
    const slider = $('slider');
    slider.max = String(frames.length - 1);
    $('replay').hidden = false;
    const show = (i) => {
      i = Math.max(0, Math.min(frames.length - 1, i));
      slider.value = String(i);
      dash.frame = frames[i];
      dash.index = i;
      showFigures(frames[i]);
      $('events').tBodies[0].textContent = '';
      dash.events = 0;
      for (let k = 0; k <= i; ++k) addEvents(frames[k].events);
      $('replay-time').textContent = fixed(frames[i].time, 2) + ' s of ' +
                                     fixed(frames[frames.length - 1].time, 2) + ' s';
      drawSoon();
    };
    let timer = null;
    const play = () => {
      if (timer) {
        clearInterval(timer);
        timer = null;
        $('play').textContent = 'play';
        return;
      }
      $('play').textContent = 'pause';
      let i = Number(slider.value) >= frames.length - 1 ? 0 : Number(slider.value);
      const wall0 = Date.now();
      const t0 = frames[i].time;
      timer = setInterval(() => {
        const t = t0 + (Date.now() - wall0) / 1000;
        while (i + 1 < frames.length && frames[i + 1].time <= t) ++i;
        show(i);
        if (i >= frames.length - 1) play();
      }, 50);
    };
    slider.addEventListener('input', () => show(Number(slider.value)));
    $('play').addEventListener('click', play);
    dash.replay = {frames: frames.length, show};
    show(0);
  }

  $('stop').addEventListener('click', stop);
  if (location.pathname === '/replay') {
    replay();
  } else {
    connect();
  }
})(window);
