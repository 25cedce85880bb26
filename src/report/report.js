// tilth report: draws the page's charts (uPlot) from the JSON in #tilth-data, runs the
// frames viewer, and records for the browser test what it drew (#tilth-layout) and any
// script error (#tilth-errors).
(function () {
  'use strict';
  const errors = [];
  const showErrors = () => {
    const el = document.getElementById('tilth-errors');
    if (el) el.textContent = errors.join('\n');
  };
  window.addEventListener('error', (e) => { errors.push(String(e.message)); showErrors(); });
  const palette = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#17becf'];
  const data = JSON.parse(document.getElementById('tilth-data').textContent);

  // A dashed vertical line at x (the start of the statistics window).
  const markAt = (x) => (u) => {
    const left = u.valToPos(x, 'x', true);
    const ctx = u.ctx;
    ctx.save();
    ctx.strokeStyle = '#888';
    ctx.setLineDash([4, 4]);
    ctx.beginPath();
    ctx.moveTo(left, u.bbox.top);
    ctx.lineTo(left, u.bbox.top + u.bbox.height);
    ctx.stroke();
    ctx.restore();
  };

  // Three significant figures whatever the scale (a loop gap of 1e-5 m is not "0").
  // uPlot passes null for the ticks it leaves unlabelled (log scales).
  const tickLabel = (v) => (v === null || v === undefined ? '' : v === 0 ? '0'
    : Math.abs(v) >= 1e-3 && Math.abs(v) < 1e5 ? String(Number(v.toPrecision(3)))
    : v.toExponential(1));

  let drawn = 0;
  for (const c of data.charts) {
    const el = document.getElementById(c.target);
    if (!el) { errors.push('no element for chart ' + c.target); continue; }
    const series = [{ label: c.x_label }];
    c.series.forEach((s, i) => {
      const colour = palette[i % palette.length];
      series.push({
        label: s.label,
        stroke: colour,
        width: 1.5,
        dash: s.dash ? [6, 4] : undefined,
        points: { show: !!s.points_only, size: 7, fill: colour },
        paths: s.points_only ? () => null : undefined,
      });
    });
    const opts = {
      title: c.title,
      width: Math.max(320, Math.min(el.clientWidth || 600, 940)),
      height: 260,
      scales: { x: { time: false }, y: c.log_y ? { distr: 3 } : {} },
      axes: [{ label: c.x_label },
             { label: c.y_label, size: 78, values: (u, ticks) => ticks.map(tickLabel) }],
      series: series,
      hooks: c.x_mark !== undefined && c.x_mark !== null ? { draw: [markAt(c.x_mark)] } : {},
    };
    new uPlot(opts, [c.x].concat(c.series.map((s) => s.y)), el);
    ++drawn;
  }

  // Frames: a slider and a play button over the run's still images.
  const view = document.getElementById('frame-view');
  if (view && data.frames && data.frames.length) {
    const slider = document.getElementById('frame-slider');
    const label = document.getElementById('frame-time');
    const play = document.getElementById('frame-play');
    const show = (k) => {
      view.src = data.frames[k];
      slider.value = String(k);
      label.textContent = 't = ' + data.frame_times[k].toFixed(3) + ' s (' + (k + 1) + ' of ' +
        data.frames.length + ')';
    };
    slider.max = String(data.frames.length - 1);
    slider.addEventListener('input', () => show(Number(slider.value)));
    let timer = null;
    play.addEventListener('click', () => {
      if (timer) { clearInterval(timer); timer = null; play.textContent = 'play'; return; }
      play.textContent = 'pause';
      timer = setInterval(() => show((Number(slider.value) + 1) % data.frames.length), 200);
    });
    show(0);
  }

  // What is on the page and where, for tests/report/check_report_in_browser.py: once the
  // images have loaded and uPlot has sized its canvases (in a microtask after creating them;
  // not requestAnimationFrame, which a headless browser may hold back).
  const record = () => {
    const layout = [];
    document.querySelectorAll('.uplot canvas, img.frame, img.figure').forEach((e) => {
      const r = e.getBoundingClientRect();
      layout.push({ kind: e.tagName.toLowerCase(), x: r.left + window.scrollX,
                    y: r.top + window.scrollY, w: r.width, h: r.height,
                    loaded: e.tagName !== 'IMG' || (e.complete && e.naturalWidth > 0) });
    });
    document.getElementById('tilth-layout').textContent = JSON.stringify(layout);
    document.body.dataset.charts = String(drawn);
    showErrors();
  };
  const later = () => setTimeout(record, 50);
  if (document.readyState === 'complete') later(); else window.addEventListener('load', later);
})();
