// The player of a plan animation written by mrmp (viz/html_animation.cpp). It reads the scene
// from the JSON in #mrmp-data, draws the agents into #dynamic and exposes window.mrmp, a small
// API the browser tests drive (seek, play, what is drawn, frame timing). No network, no
// libraries: the page is self-contained.
(function () {
  'use strict';
  const SVGNS = 'http://www.w3.org/2000/svg';
  const TWO_PI = 2 * Math.PI;
  const $ = (id) => document.getElementById(id);
  const D = JSON.parse($('mrmp-data').textContent);
  const H = D.horizon;
  const n = D.agents.length;
  const cfg = D.cfg;
  const yaws = D.yaw || null;
  const frame = {minX: D.frame[0], minY: D.frame[1], maxX: D.frame[2], maxY: D.frame[3],
                 yUp: D.frame[4] === 1};

  // std::remainder(x, 2 pi) up to ties: x reduced to [-pi, pi].
  const rem = (x) => x - TWO_PI * Math.round(x / TWO_PI);
  const toWorld = (x, y) => [x + frame.minX, frame.yUp ? frame.maxY - y : y + frame.minY];
  const round3 = (v) => Math.round(v * 1000) / 1000;

  // Per agent: keyframe times, configuration indices and trail length up to each keyframe.
  const tracks = D.agents.map((a) => {
    const m = a.k.length;
    const times = new Float64Array(m);
    const cum = new Float64Array(m);
    for (let i = 1; i < m; ++i) {
      times[i] = times[i - 1] + a.d[i - 1];
      const p = 2 * a.k[i - 1], q = 2 * a.k[i];
      cum[i] = cum[i - 1] + Math.hypot(cfg[q] - cfg[p], cfg[q + 1] - cfg[p + 1]);
    }
    return {k: a.k, times, cum, cursor: 0, x: undefined, y: undefined, yaw: undefined,
            trailLength: -1, trailSeg: 0, trailX: 0, trailY: 0};
  });

  // The index i of the keyframe segment [times[i], times[i + 1]) holding t (last: m - 1).
  function segment(tr, t) {
    const times = tr.times;
    const m = times.length;
    let i = tr.cursor;
    if (i >= m || times[i] > t) {
      let lo = 0, hi = m - 1;  // binary search: largest i with times[i] <= t
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (times[mid] <= t) lo = mid; else hi = mid - 1;
      }
      i = lo;
    }
    while (i + 1 < m && times[i + 1] <= t) ++i;
    tr.cursor = i;
    return i;
  }

  // Pose at time t in the picture's frame: [x, y, yaw (radians), trail length, segment].
  function pose(tr, t) {
    const i = segment(tr, t);
    const ka = tr.k[i];
    if (i + 1 >= tr.times.length || t <= tr.times[i]) {
      return [cfg[2 * ka], cfg[2 * ka + 1], yaws ? yaws[ka] : 0, tr.cum[i], i];
    }
    const kb = tr.k[i + 1];
    const s = (t - tr.times[i]) / (tr.times[i + 1] - tr.times[i]);
    const x = cfg[2 * ka] + s * (cfg[2 * kb] - cfg[2 * ka]);
    const y = cfg[2 * ka + 1] + s * (cfg[2 * kb + 1] - cfg[2 * ka + 1]);
    const yaw = yaws ? rem(yaws[ka] + s * rem(yaws[kb] - yaws[ka])) : 0;
    return [x, y, yaw, tr.cum[i] + s * (tr.cum[i + 1] - tr.cum[i]), i];
  }

  // Trails are painted on a canvas under the agents, incrementally: each frame strokes only
  // what every agent moved since the last one, so a frame costs the same however long the
  // trails are. Going back in time (or zooming) repaints them whole.
  const canvas = $('trail-canvas');
  const ctx = canvas.getContext('2d');
  let trailsOn = $('show-trails').checked;
  function fitCanvas() {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(1, Math.round(r.width * dpr));
    canvas.height = Math.max(1, Math.round(r.height * dpr));
    const m = $('dynamic').getScreenCTM();
    if (m) {
      ctx.setTransform(m.a * dpr, m.b * dpr, m.c * dpr, m.d * dpr, (m.e - r.left) * dpr,
                       (m.f - r.top) * dpr);
    }
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    // At least a pixel and a half wide, so that trails stay visible on large maps.
    const pixels = m ? Math.hypot(m.a, m.b) : 1;  // CSS pixels per scene unit
    ctx.lineWidth = Math.max(D.style.trail, 1.5 / Math.max(pixels, 1e-9));
    for (const tr of tracks) tr.trailLength = -1;  // repaint on the next draw
  }
  function paintTrail(tr, colour, p) {
    if (tr.trailLength < 0) {  // from the start
      tr.trailLength = 0;
      tr.trailSeg = 0;
      tr.trailX = cfg[2 * tr.k[0]];
      tr.trailY = cfg[2 * tr.k[0] + 1];
    }
    if (p[3] <= tr.trailLength) return;
    ctx.strokeStyle = colour;
    ctx.beginPath();
    ctx.moveTo(tr.trailX, tr.trailY);
    for (let q = tr.trailSeg + 1; q <= p[4]; ++q) {
      ctx.lineTo(cfg[2 * tr.k[q]], cfg[2 * tr.k[q] + 1]);
    }
    ctx.lineTo(p[0], p[1]);
    ctx.stroke();
    tr.trailLength = p[3];
    tr.trailSeg = p[4];
    tr.trailX = p[0];
    tr.trailY = p[1];
  }

  function el(name, attrs, parent) {
    const e = document.createElementNS(SVGNS, name);
    for (const key in attrs) e.setAttribute(key, attrs[key]);
    if (parent) parent.appendChild(e);
    return e;
  }

  // The drawing.
  const agentLayer = $('agents'), labelLayer = $('labels');
  const conflictLayer = $('conflicts');
  const agents = [], labels = [];
  const fontSize = D.style.marker * 1.6;
  for (let i = 0; i < n; ++i) {
    const a = D.agents[i], tr = tracks[i], colour = D.colours[i];
    const g = el('g', {class: 'agent', 'data-agent': i}, agentLayer);
    // A dot of a few pixels under the outline keeps the agent visible on large maps.
    el('path', {d: 'M0 0h0', class: 'dot', stroke: colour}, g);
    el('polygon', {points: D.footprints[a.fp].points, fill: colour,
                   'stroke-width': D.style.outline}, g);
    el('title', {}, g).textContent = a.name;
    agents.push(g);
    const label = el('text', {class: 'label', 'font-size': fontSize}, labelLayer);
    label.textContent = String(i);
    labels.push(label);
  }
  const maxMarkers = 2000;
  const conflicts = D.conflicts.map((c, index) => {
    const [a, b, t0, t1, x, y, kind] = c;
    const r = 1.6 * Math.max(D.footprints[D.agents[a].fp].radius,
                             D.footprints[D.agents[b].fp].radius);
    const w = toWorld(x, y);
    const when = t0 === t1 ? 'at time ' + t0 : 'between times ' + t0 + ' and ' + t1;
    const text = D.agents[a].name + ' and ' + D.agents[b].name + ' collide ' + when + ' at (' +
                 round3(w[0]) + ', ' + round3(w[1]) + ')';
    let marker = null;
    if (index < maxMarkers) {
      marker = el('circle', {class: 'conflict', cx: x, cy: y, r,
                             'stroke-width': 2 * D.style.outline, 'data-conflict': index},
                  conflictLayer);
      el('title', {}, marker).textContent = text;
      marker.style.display = 'none';
    }
    return {a, b, t0, t1, x, y, kind: kind ? 'motion' : 'vertex', text, marker, shown: false};
  });

  // Controls.
  const slider = $('slider'), timeLabel = $('time'), playButton = $('play');
  const speedSelect = $('speed');
  slider.max = H;
  let now = 0, playing = false, speed = 1, last = null, showLabels = n <= 30;
  const speeds = [0.25, 0.5, 1, 2, 4, 8, 16, 32, 64];
  for (const s of speeds) {
    const o = document.createElement('option');
    o.value = s;
    o.textContent = s + ' steps/s';
    speedSelect.appendChild(o);
  }
  function setSpeed(s) {
    speed = s;
    speedSelect.value = String(s);
    if (speedSelect.value !== String(s)) {  // not a listed speed: add it
      const o = document.createElement('option');
      o.value = s;
      o.textContent = s + ' steps/s';
      speedSelect.appendChild(o);
      speedSelect.value = String(s);
    }
  }
  const goal = Math.max(1, H / 15);  // the plan in about 15 s, at least a step a second
  setSpeed(D.speed > 0 ? D.speed
                       : speeds.reduce((b, s) => (Math.abs(s - goal) < Math.abs(b - goal) ? s : b), 1));

  const hit = new Uint8Array(n), wasHit = new Uint8Array(n);

  function draw(t) {
    now = Math.min(Math.max(Number(t) || 0, 0), H);
    let repaint = false;  // back in time: the trails are painted again from the start
    hit.fill(0);
    for (const c of conflicts) {
      const shown = now >= c.t0 - 0.5 && now <= c.t1 + 0.5;
      if (shown) hit[c.a] = hit[c.b] = 1;
      if (c.marker && shown !== c.shown) c.marker.style.display = shown ? '' : 'none';
      c.shown = shown;
    }
    for (let i = 0; i < n; ++i) {
      const tr = tracks[i];
      const p = pose(tr, now);
      // Waiting and finished agents keep their transform: no work, nothing to repaint.
      if (p[0] !== tr.x || p[1] !== tr.y || p[2] !== tr.yaw) {
        tr.x = p[0];
        tr.y = p[1];
        tr.yaw = p[2];
        agents[i].setAttribute('transform', 'translate(' + p[0] + ' ' + p[1] + ') rotate(' +
                               (p[2] * 180 / Math.PI) + ')');
        if (showLabels) {
          labels[i].setAttribute('x', p[0]);
          labels[i].setAttribute('y', p[1]);
        }
      }
      if (hit[i] !== wasHit[i]) {
        agents[i].classList.toggle('hit', hit[i] === 1);
        wasHit[i] = hit[i];
      }
      if (trailsOn) {
        if (p[3] < tr.trailLength) repaint = true;
        else if (!repaint) paintTrail(tr, D.colours[i], p);
      }
    }
    if (repaint) {
      ctx.save();
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      ctx.restore();
      for (let i = 0; i < n; ++i) {
        tracks[i].trailLength = -1;
        paintTrail(tracks[i], D.colours[i], pose(tracks[i], now));
      }
    }
    slider.value = now;
    timeLabel.textContent = 't = ' + now.toFixed(2) + ' / ' + H;
  }

  function play() {
    if (now >= H) now = 0;
    playing = true;
    last = null;
    playButton.textContent = 'Pause';
  }
  function pause() {
    playing = false;
    playButton.textContent = 'Play';
  }
  function step(direction) {
    pause();
    draw(direction > 0 ? Math.floor(now + 1e-9) + 1 : Math.ceil(now - 1e-9) - 1);
  }
  // Frame timing, for the benchmark: timestamps of the frames drawn while it runs.
  let frameTimes = null;
  function tick(ts) {
    if (frameTimes) frameTimes.push(ts);
    if (playing) {
      if (last !== null) {
        let t = now + (ts - last) / 1000 * speed;
        if (t >= H) {
          t = frameTimes ? t % Math.max(H, 1e-9) : H;  // the benchmark loops
          if (!frameTimes) pause();
        }
        draw(t);
      }
      last = ts;
    }
    requestAnimationFrame(tick);
  }

  playButton.addEventListener('click', () => (playing ? pause() : play()));
  $('back').addEventListener('click', () => step(-1));
  $('fwd').addEventListener('click', () => step(1));
  speedSelect.addEventListener('change', () => setSpeed(Number(speedSelect.value)));
  slider.addEventListener('input', () => {
    pause();
    draw(Number(slider.value));
  });
  $('show-trails').addEventListener('change', (e) => {
    trailsOn = e.target.checked;
    canvas.style.display = trailsOn ? '' : 'none';
    if (trailsOn) fitCanvas();
    draw(now);
  });
  $('show-roadmap').addEventListener('change', (e) => {
    $('roadmaps').style.display = e.target.checked ? '' : 'none';
  });
  $('show-labels').checked = showLabels;
  labelLayer.style.display = showLabels ? '' : 'none';
  $('show-labels').addEventListener('change', (e) => {
    showLabels = e.target.checked;
    labelLayer.style.display = showLabels ? '' : 'none';
    for (const tr of tracks) tr.x = undefined;  // place the labels on the next draw
    draw(now);
  });
  document.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' && e.target.type !== 'checkbox') return;
    if (e.key === ' ') { e.preventDefault(); playing ? pause() : play(); }
    if (e.key === 'ArrowRight') step(1);
    if (e.key === 'ArrowLeft') step(-1);
  });

  // Zoom with the wheel, pan by dragging, double-click to reset: both layers share a viewBox.
  const views = [$('static'), $('dynamic')];
  const home = views[0].getAttribute('viewBox').split(' ').map(Number);
  let box = home.slice();
  const setBox = (b) => {
    box = b;
    for (const v of views) v.setAttribute('viewBox', b.join(' '));
    fitCanvas();
    draw(now);
  };
  const stage = $('stage');
  stage.addEventListener('wheel', (e) => {
    e.preventDefault();
    const r = stage.getBoundingClientRect();
    const f = e.deltaY > 0 ? 1.15 : 1 / 1.15;
    const s = Math.max(box[2] / r.width, box[3] / r.height);
    const cx = box[0] + box[2] / 2 + (e.clientX - r.left - r.width / 2) * s;
    const cy = box[1] + box[3] / 2 + (e.clientY - r.top - r.height / 2) * s;
    setBox([cx - (cx - box[0]) * f, cy - (cy - box[1]) * f, box[2] * f, box[3] * f]);
  }, {passive: false});
  let drag = null;
  stage.addEventListener('mousedown', (e) => { drag = [e.clientX, e.clientY, box.slice()]; });
  window.addEventListener('mouseup', () => { drag = null; });
  window.addEventListener('mousemove', (e) => {
    if (!drag) return;
    const r = stage.getBoundingClientRect();
    const s = Math.max(drag[2][2] / r.width, drag[2][3] / r.height);
    setBox([drag[2][0] - (e.clientX - drag[0]) * s, drag[2][1] - (e.clientY - drag[1]) * s,
            drag[2][2], drag[2][3]]);
  });
  stage.addEventListener('dblclick', () => setBox(home.slice()));

  // The conflict list and the marks under the slider.
  const list = $('conflict-list'), ticks = $('conflict-ticks');
  const listed = Math.min(conflicts.length, 500);
  for (let i = 0; i < listed; ++i) {
    const c = conflicts[i];
    const li = document.createElement('li');
    const b = document.createElement('button');
    b.textContent = 't = ' + c.t0;
    b.addEventListener('click', () => { pause(); draw(c.t0); });
    li.appendChild(b);
    li.appendChild(document.createTextNode(' ' + c.text));
    list.appendChild(li);
    const mark = document.createElement('span');
    mark.style.left = (H > 0 ? 100 * c.t0 / H : 0) + '%';
    mark.title = c.text;
    ticks.appendChild(mark);
  }
  if (conflicts.length === 0) {
    const li = document.createElement('li');
    li.textContent = 'none';
    list.appendChild(li);
  }
  if (conflicts.length > listed || D.truncated) {
    const li = document.createElement('li');
    li.textContent = '... and more (' + conflicts.length + (D.truncated ? '+' : '') +
                     ' in all)';
    list.appendChild(li);
  }

  fitCanvas();
  draw(0);
  new ResizeObserver(() => {
    fitCanvas();
    draw(now);
  }).observe(stage);
  requestAnimationFrame(tick);

  // The test API.
  let readyMs = null;
  requestAnimationFrame(() => requestAnimationFrame(() => { readyMs = performance.now(); }));
  window.mrmp = {
    horizon: H,
    agents: n,
    frame,
    seek(t) { pause(); draw(t); return now; },
    time: () => now,
    play,
    pause,
    playing: () => playing,
    step,
    setSpeed,
    speed: () => speed,
    // What is drawn, read back from the DOM: each agent's transform (picture frame, degrees)
    // and its position in world coordinates; which agents are marked as colliding; which
    // conflict markers are visible.
    drawn() {
      const out = [];
      for (let i = 0; i < n; ++i) {
        const list = agents[i].transform.baseVal;
        let m = $('dynamic').createSVGMatrix();
        for (let j = 0; j < list.numberOfItems; ++j) m = m.multiply(list.getItem(j).matrix);
        const w = toWorld(m.e, m.f);
        out.push({x: m.e, y: m.f, deg: Math.atan2(m.b, m.a) * 180 / Math.PI, wx: w[0], wy: w[1],
                  hit: agents[i].classList.contains('hit')});
      }
      const markers = [];
      for (const c of conflictLayer.children) {
        if (c.style.display !== 'none') markers.push(Number(c.dataset.conflict));
      }
      return {t: now, agents: out, markers};
    },
    conflicts: () => conflicts.map((c) => {
      const w = toWorld(c.x, c.y);
      return {a: c.a, b: c.b, t0: c.t0, t1: c.t1, x: w[0], y: w[1], kind: c.kind, text: c.text};
    }),
    errors: () => (window.mrmpErrors || []).slice(),
    ready: () => readyMs !== null,
    readyMs: () => readyMs,
    // Plays for `seconds` at `steps` timesteps per second (looping) and reports the frame rate:
    // mean, the lowest over any one-second window, and the longest frame.
    benchmark(seconds, steps) {
      return new Promise((resolve) => {
        setSpeed(steps || speed);
        draw(0);
        frameTimes = [];
        play();
        setTimeout(() => {
          const ts = frameTimes;
          frameTimes = null;
          pause();
          const span = (ts[ts.length - 1] - ts[0]) / 1000;
          let worst = 0, minWindow = Infinity;
          for (let i = 1; i < ts.length; ++i) worst = Math.max(worst, ts[i] - ts[i - 1]);
          for (let i = 0, j = 0; i < ts.length; ++i) {
            while (j < ts.length && ts[j] - ts[i] <= 1000) ++j;
            if (ts[ts.length - 1] - ts[i] < 1000) break;
            minWindow = Math.min(minWindow, j - i - 1);
          }
          resolve({frames: ts.length, seconds: span, fps: (ts.length - 1) / span,
                   min_fps_1s: minWindow === Infinity ? null : minWindow,
                   worst_frame_ms: worst});
        }, seconds * 1000);
      });
    },
  };
})();
