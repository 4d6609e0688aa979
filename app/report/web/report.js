// The behaviour of report.html: draws the charts from the data the page carries
// (window.CELLGUARD_REPORT, written by app/run/report_html.cpp) with charts.js, filters the
// event table by kind and seeks the overlay video to an event's time or to the time clicked in
// a chart.
(function () {
  'use strict';
  const data = window.CELLGUARD_REPORT;
  const charts = window.cellguardCharts;

  function chart(id, build) {
    const el = document.getElementById(id);
    if (el) build(el);
  }

  function drawCharts() {
    const end = data.t1;
    chart('chart-state', (el) =>
      charts.stateChart(el, {t: data.state.t, state: data.state.s, names: data.state_names,
                             events: data.events}, {end: end}));
    chart('chart-distance', (el) =>
      charts.distanceChart(el, data.distance, {omega: data.zones.omega, delta: data.zones.delta}));
    chart('chart-timing', (el) => charts.timingChart(el, data.timing));
    if (data.latency) chart('chart-latency', (el) => charts.latencyChart(el, data.latency));
  }

  // Filter buttons: data-filter="all" or an event group (halt, confirm, press, fault, other).
  function filters() {
    const buttons = document.querySelectorAll('#event-filters button');
    const rows = document.querySelectorAll('#events tbody tr');
    buttons.forEach((b) =>
      b.addEventListener('click', () => {
        const f = b.dataset.filter;
        buttons.forEach((o) => o.classList.toggle('active', o === b));
        rows.forEach((r) => {
          r.hidden = f !== 'all' && r.dataset.kind !== f;
        });
      }));
  }

  // A link with data-video="seconds" seeks the overlay video there and zooms the charts to the
  // ten seconds around the event.
  function seeking() {
    const video = document.getElementById('overlay-video');
    document.querySelectorAll('[data-video]').forEach((a) =>
      a.addEventListener('click', (ev) => {
        ev.preventDefault();
        const t = parseFloat(a.dataset.video);
        const run = parseFloat(a.dataset.time);
        if (video && Number.isFinite(t)) {
          video.currentTime = t;
          video.pause();
          video.scrollIntoView({behavior: 'smooth', block: 'center'});
        }
        if (Number.isFinite(run)) charts.zoomTo(run - 5, run + 5);
      }));
  }

  // The video time of a run time (data.video_map: anchors after which both advance together).
  function videoTime(t) {
    const m = data.video_map;
    if (!m || !m.t.length) return NaN;
    let k = 0;
    while (k + 1 < m.t.length && m.t[k + 1] <= t) ++k;
    return Math.max(0, m.v[k] + (t - m.t[k]) + m.frame_s / 2);
  }

  // A click on a chart (not the end of a drag that zooms) seeks the video to that time.
  function chartSeeking() {
    const video = document.getElementById('overlay-video');
    if (!video || !data.video_map) return;
    for (const u of charts.instances) {
      let down = null;
      u.over.addEventListener('mousedown', (e) => (down = e.clientX));
      u.over.addEventListener('click', (e) => {
        if (down !== null && Math.abs(e.clientX - down) > 3) return;
        const t = u.posToVal(e.offsetX, 'x');
        const v = videoTime(t);
        if (Number.isFinite(v)) video.currentTime = Math.min(v, video.duration || v);
      });
      u.over.title = 'click: show this moment in the overlay video';
    }
  }

  drawCharts();
  chartSeeking();
  filters();
  seeking();
})();
