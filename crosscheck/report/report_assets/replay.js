// index.html's script: the folded sections and their deep links, then the replays.
//
// Sections (every scene, the errata, the profiles) are <details> inside a <section id=NAME>, folded until opened.
// A link to #NAME, from the page or in the address (on load and on every hashchange), opens that section and every
// folded one around its target, then scrolls it into view. Works before and without the replays below.
(function () {
  "use strict";
  function openTarget(id) {
    var target = id && document.getElementById(id);
    if (!target) return null;
    var own = target.querySelector(":scope > details");
    if (own) own.open = true;
    for (var e = target; e; e = e.parentElement) if (e.tagName === "DETAILS") e.open = true;
    return target;
  }
  function fromHash() {
    var id = decodeURIComponent(window.location.hash.slice(1));
    var target = openTarget(id);
    if (target) target.scrollIntoView({ block: "start" });
  }
  document.addEventListener("click", function (ev) {
    var a = ev.target.closest && ev.target.closest("a[href^='#']");
    if (!a) return;
    var id = decodeURIComponent(a.getAttribute("href").slice(1));
    // Same hash again (no hashchange): open and scroll here; otherwise the hashchange below does it.
    if (openTarget(id) && "#" + id === decodeURIComponent(window.location.hash)) {
      ev.preventDefault();
      document.getElementById(id).scrollIntoView({ block: "start" });
    }
  });
  window.addEventListener("hashchange", fromHash);
  function setAll(open) {
    document.querySelectorAll("details.fold").forEach(function (d) { d.open = open; });
  }
  var openAll = document.getElementById("open-all"), foldAll = document.getElementById("fold-all");
  if (openAll) openAll.addEventListener("click", function () { setAll(true); });
  if (foldAll) foldAll.addEventListener("click", function () { setAll(false); });
  if (window.location.hash) fromHash();
})();

// The replays: every profile of a scene side by side on one clock (slider, play/pause, speed).
// The data (script#replay-data) holds, per scene, the frames of each run as changes since the previous frame in
// quanta (positions in units of q, angles of aq); decoded once here into world coordinates.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("replay-data").textContent);
  var byScene = {};
  data.forEach(function (sc) { byScene[sc.scene] = sc; });

  function decode(sc, run) {
    var n = sc.bodies.length, k = sc.k, out = new Float64Array(sc.frames * n * k), acc = new Float64Array(n * k);
    for (var i = 0; i < out.length; ++i) {
      var c = i % (n * k);
      acc[c] += run.d[i];
      out[i] = acc[c] * ((c % k) === 2 ? sc.aq : sc.q);
    }
    return out;
  }

  function Replay(root) {
    var sc = byScene[root.dataset.scene];
    this.root = root;
    this.sc = sc;
    this.states = sc.runs.map(function (run) { return decode(sc, run); });
    this.canvases = Array.prototype.slice.call(root.querySelectorAll("canvas"));
    this.slider = root.querySelector("input.time");
    this.button = root.querySelector("button.play");
    this.speed = root.querySelector("select.speed");
    this.clock = root.querySelector(".clock");
    this.frame = 0;
    this.playing = false;
    this.t = 0;  // simulated time while playing, s
    var self = this;
    this.slider.addEventListener("input", function () { self.pause(); self.show(+self.slider.value); });
    this.button.addEventListener("click", function () { self.playing ? self.pause() : self.play(); });
    this.show(0);
  }

  Replay.prototype.play = function () {
    if (this.frame >= this.sc.frames - 1) this.show(0);  // from the start again
    this.playing = true;
    this.button.textContent = "Pause";
    this.t = this.frame * this.sc.frameDt;
    var self = this, last = null;
    function tick(now) {
      if (!self.playing) return;
      if (last !== null) self.t += (now - last) / 1000 * (+self.speed.value);
      last = now;
      var f = Math.min(self.sc.frames - 1, Math.floor(self.t / self.sc.frameDt + 1e-9));
      if (f !== self.frame) self.show(f);
      if (f >= self.sc.frames - 1) { self.pause(); return; }
      window.requestAnimationFrame(tick);
    }
    window.requestAnimationFrame(tick);
  };

  Replay.prototype.pause = function () {
    this.playing = false;
    this.button.textContent = "Play";
  };

  Replay.prototype.show = function (f) {
    this.frame = f;
    this.slider.value = String(f);
    this.root.dataset.frame = String(f);
    this.clock.textContent = "t = " + (f * this.sc.frameDt).toFixed(3) + " s";
    for (var i = 0; i < this.canvases.length; ++i) this.draw(this.canvases[i], this.states[i], this.sc.runs[i].colour, f);
  };

  Replay.prototype.draw = function (canvas, states, colour, f) {
    var sc = this.sc, v = sc.view, n = sc.bodies.length, k = sc.k;
    var ctx = canvas.getContext("2d"), W = canvas.width, H = canvas.height;
    var s = W / (v[2] - v[0]);
    function px(x) { return (x - v[0]) * s; }
    function py(y) { return H - (y - v[1]) * s; }
    ctx.clearRect(0, 0, W, H);
    // Static geometry: planes (solid side shaded), spheres, triangles, in grey.
    ctx.fillStyle = "#e4e4e4";
    ctx.strokeStyle = "#555";
    ctx.lineWidth = 1.5;
    sc.planes.forEach(function (p) {
      var tx = -p[3], ty = p[2], L = 4 * (v[2] - v[0] + v[3] - v[1]);
      var ax = p[0] - tx * L, ay = p[1] - ty * L, bx = p[0] + tx * L, by = p[1] + ty * L;
      ctx.beginPath();
      ctx.moveTo(px(ax), py(ay)); ctx.lineTo(px(bx), py(by));
      ctx.lineTo(px(bx - p[2] * L), py(by - p[3] * L)); ctx.lineTo(px(ax - p[2] * L), py(ay - p[3] * L));
      ctx.closePath(); ctx.fill();
      ctx.beginPath(); ctx.moveTo(px(ax), py(ay)); ctx.lineTo(px(bx), py(by)); ctx.stroke();
    });
    sc.spheres.forEach(function (c) {
      ctx.beginPath(); ctx.arc(px(c[0]), py(c[1]), c[2] * s, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    });
    sc.triangles.forEach(function (t) {
      ctx.beginPath(); ctx.moveTo(px(t[0]), py(t[1])); ctx.lineTo(px(t[2]), py(t[3])); ctx.lineTo(px(t[4]), py(t[5]));
      ctx.closePath(); ctx.fill(); ctx.stroke();
    });
    var base = f * n * k;
    function at(b, j) { return states[base + b * k + j]; }
    // Trails of the centres up to this frame (scenes of a few bodies).
    if (n <= 8) {
      ctx.strokeStyle = "rgba(0,0,0,0.18)";
      ctx.lineWidth = 1;
      for (var b = 0; b < n; ++b) {
        ctx.beginPath();
        for (var g = 0; g <= f; ++g) {
          var o = g * n * k + b * k;
          if (g === 0) ctx.moveTo(px(states[o]), py(states[o + 1])); else ctx.lineTo(px(states[o]), py(states[o + 1]));
        }
        ctx.stroke();
      }
    }
    // Springs, then the bodies in the profile's colour.
    ctx.strokeStyle = "#333";
    ctx.lineWidth = 1;
    sc.springs.forEach(function (sp) {
      var x2 = sp[1] < 0 ? sp[2] : at(sp[1], 0), y2 = sp[1] < 0 ? sp[3] : at(sp[1], 1);
      ctx.beginPath(); ctx.moveTo(px(at(sp[0], 0)), py(at(sp[0], 1))); ctx.lineTo(px(x2), py(y2)); ctx.stroke();
    });
    ctx.fillStyle = colour;
    ctx.strokeStyle = "#000";
    for (var i = 0; i < n; ++i) {
      var body = sc.bodies[i], x = at(i, 0), y = at(i, 1);
      ctx.globalAlpha = 0.75;
      ctx.beginPath();
      if (body.s === "poly") {
        var a = k === 3 ? at(i, 2) : 0, c = Math.cos(a), sn = Math.sin(a), vs = body.v;
        for (var j = 0; j < vs.length; j += 2) {
          var wx = x + c * vs[j] - sn * vs[j + 1], wy = y + sn * vs[j] + c * vs[j + 1];
          if (j === 0) ctx.moveTo(px(wx), py(wy)); else ctx.lineTo(px(wx), py(wy));
        }
        ctx.closePath();
      } else {
        ctx.arc(px(x), py(y), body.s === "circle" ? Math.max(1.5, body.r * s) : 3, 0, 2 * Math.PI);
      }
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.stroke();
    }
  };

  document.querySelectorAll("div.replay").forEach(function (root) { new Replay(root); });
  document.body.dataset.ready = "1";
})();
