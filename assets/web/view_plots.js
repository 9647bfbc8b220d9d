// Metric plots against time (2-D canvas), from metrics.csv: a cursor follows the
// replay time and a click on a plot seeks the replay to the time under the pointer.
'use strict';

var StarlingPlots = (function () {
  var SERIES = [
    { key: 'order', label: 'order \u03a6', unit: '' },
    { key: 'safety', label: 'safety \u03a6s', unit: '' },
    { key: 'tracking_error', label: 'tracking error', unit: 'm' },
    { key: 'min_obstacle_clearance', label: 'min clearance', unit: 'm' },
  ];
  var PAD = { l: 42, r: 6, t: 14, b: 14 };

  function Plots(container, metrics, duration, onSeek) {
    this.t = metrics.t;
    this.duration = duration;
    var self = this;
    this.plots = SERIES.map(function (s) {
      var canvas = document.createElement('canvas');
      canvas.title = s.label + ' (click to jump there)';
      container.appendChild(canvas);
      var p = { series: s, values: metrics[s.key] || [], canvas: canvas, base: document.createElement('canvas') };
      canvas.addEventListener('click', function (ev) {
        var r = canvas.getBoundingClientRect();
        var f = (ev.clientX - r.left - PAD.l) / (r.width - PAD.l - PAD.r);
        onSeek(Math.min(1, Math.max(0, f)) * self.duration);
      });
      return p;
    });
    this.layout();
  }

  function range(values) {
    var lo = Infinity, hi = -Infinity;
    values.forEach(function (v) { if (v !== null && isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } });
    if (lo > hi) return null;
    if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
    return [lo, hi];
  }

  // Draws each plot's axes and curve once per size into an off-screen canvas.
  Plots.prototype.layout = function () {
    var self = this;
    this.plots.forEach(function (p) {
      var w = p.canvas.clientWidth || 300, h = p.canvas.clientHeight || 90;
      p.canvas.width = p.base.width = w; p.canvas.height = p.base.height = h;
      var g = p.base.getContext('2d'), yr = range(p.values);
      g.fillStyle = '#fff'; g.fillRect(0, 0, w, h);
      g.strokeStyle = '#bbb'; g.strokeRect(PAD.l, PAD.t, w - PAD.l - PAD.r, h - PAD.t - PAD.b);
      g.fillStyle = '#333'; g.font = '11px sans-serif';
      g.fillText(p.series.label + (p.series.unit ? ' (' + p.series.unit + ')' : ''), PAD.l + 2, 11);
      if (!yr) { g.fillText('none recorded', PAD.l + 8, h / 2 + 4); return; }
      g.textAlign = 'right';
      g.fillText(fmt(yr[1]), PAD.l - 3, PAD.t + 8);
      g.fillText(fmt(yr[0]), PAD.l - 3, h - PAD.b);
      g.textAlign = 'left';
      g.fillText('0', PAD.l, h - 2);
      g.textAlign = 'right';
      g.fillText(self.duration.toFixed(0) + ' s', w - PAD.r, h - 2);
      g.textAlign = 'left';
      g.strokeStyle = '#2666D9'; g.lineWidth = 1.2; g.beginPath();
      var pen = false;
      for (var i = 0; i < p.values.length; ++i) {
        var v = p.values[i];
        if (v === null || !isFinite(v)) { pen = false; continue; }
        var x = self.x(p, self.t[i]), y = PAD.t + (yr[1] - v) / (yr[1] - yr[0]) * (h - PAD.t - PAD.b);
        if (pen) g.lineTo(x, y); else g.moveTo(x, y);
        pen = true;
      }
      g.stroke();
    });
  };

  Plots.prototype.x = function (p, t) {
    return PAD.l + t / (this.duration || 1) * (p.canvas.width - PAD.l - PAD.r);
  };

  function fmt(v) { return Math.abs(v) >= 100 ? v.toFixed(0) : Math.abs(v) >= 1 ? v.toFixed(1) : v.toFixed(2); }

  // The value of each plotted metric nearest to time t.
  Plots.prototype.valuesAt = function (t) {
    var i = 0, ts = this.t;
    while (i + 1 < ts.length && ts[i + 1] <= t) ++i;
    var out = {};
    this.plots.forEach(function (p) { out[p.series.key] = p.values[i]; });
    return out;
  };

  Plots.prototype.cursor = function (t) {
    var self = this;
    this.plots.forEach(function (p) {
      var g = p.canvas.getContext('2d'), x = self.x(p, t);
      g.drawImage(p.base, 0, 0);
      g.strokeStyle = '#d22'; g.lineWidth = 1; g.beginPath();
      g.moveTo(x, PAD.t); g.lineTo(x, p.canvas.height - PAD.b); g.stroke();
    });
  };

  return { Plots: Plots };
})();
