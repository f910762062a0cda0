// Live time series (uPlot): x is sim time in seconds; each plot keeps the last
// WINDOW seconds and is redrawn a few times a second, not per message.
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";

const WINDOW = 120;

export class Plot {
  constructor(el, series) {
    this.el = el;
    this.t = [];
    this.ys = [];
    this.names = [];
    this.colors = [];
    this.dirty = false;
    this.u = null;
    for (const s of series ?? []) this.series(s.name, s.color);
  }

  /// index of the series `name`, made on first use
  series(name, color = "#333") {
    let i = this.names.indexOf(name);
    if (i >= 0) return i;
    this.names.push(name);
    this.colors.push(color);
    this.ys.push(new Array(this.t.length).fill(null));
    if (this.u) this.u.destroy();
    this.u = null;
    return this.names.length - 1;
  }

  /// values at time t (s): {seriesName: value}
  add(t, values) {
    const last = this.t.length ? this.t[this.t.length - 1] : -Infinity;
    if (t < last) this.clear(); // a bag was scrubbed back
    if (t !== last) {
      this.t.push(t);
      for (const y of this.ys) y.push(null);
    }
    for (const [name, v] of Object.entries(values)) this.ys[this.series(name)][this.t.length - 1] = v;
    while (this.t.length > 2 && this.t[0] < t - WINDOW) {
      this.t.shift();
      for (const y of this.ys) y.shift();
    }
    this.dirty = true;
  }

  clear() {
    this.t = [];
    this.ys = this.ys.map(() => []);
    this.dirty = true;
  }

  reset() {
    this.names = [];
    this.colors = [];
    this.ys = [];
    this.t = [];
    if (this.u) this.u.destroy();
    this.u = null;
    this.dirty = true;
  }

  draw() {
    if (!this.dirty) return;
    this.dirty = false;
    const width = this.el.clientWidth || 300;
    if (!this.u) {
      this.u = new uPlot(
        {
          width,
          height: 130,
          legend: { show: this.names.length <= 4 },
          scales: { x: { time: false } },
          axes: [{ size: 28 }, { size: 40 }],
          series: [{ label: "t (s)" }, ...this.names.map((n, i) => ({ label: n, stroke: this.colors[i], width: 1.5 }))],
        },
        [this.t, ...this.ys],
        this.el,
      );
    } else {
      if (this.u.width !== width) this.u.setSize({ width, height: 130 });
      this.u.setData([this.t, ...this.ys]);
    }
  }
}
