// The walk viewer of `evobiped simulate --html` and `evobiped report` (crates/evobiped/src/viewer.rs
// writes the data and inlines this file after three.js, which it exposes as window.THREE).
//
// evobipedViewer(root, data, onStatus): builds the 3D scene (z up, as the simulation: x forward,
// y to the left) inside `root`, which holds a .vw-canvas box, a .vw-bar of controls and a
// .vw-plots box of gait-cycle plots (SVG, drawn by Rust), and animates the recorded frames.
// onStatus({frames, duration_s, segments}) is called after the first frames are drawn and then
// every 30 frames: the pages' self-check.
(function () {
  'use strict';

  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  function evobipedViewer(root, data, onStatus) {
    const T = window.THREE;
    const n = data.n;
    const nseg = data.nseg;
    const fps = data.fps;

    // Controls.
    const bar = root.querySelector('.vw-bar');
    const play = el('button', { type: 'button', title: 'play / pause (space)' }, 'pause');
    const scrub = el('input', { type: 'range', min: '0', max: String(n - 1), value: '0', step: '1' });
    const speedSel = el('select', { title: 'playback speed' });
    for (const s of [0.1, 0.25, 0.5, 1, 2]) {
      const o = el('option', { value: String(s) }, s + 'x');
      if (s === 1) o.selected = true;
      speedSel.appendChild(o);
    }
    const viewSel = el('select', { title: 'camera' });
    for (const v of ['side', 'oblique', 'front', 'top']) viewSel.appendChild(el('option', { value: v }, v + ' view'));
    const followBox = el('input', { type: 'checkbox', checked: 'checked' });
    const followLabel = el('label', {}, ' follow');
    followLabel.prepend(followBox);
    const readout = el('span', { class: 'vw-time' });
    bar.append(play, scrub, speedSel, viewSel, followLabel, readout);

    // Scene: z up.
    const box = root.querySelector('.vw-canvas');
    const renderer = new T.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    box.appendChild(renderer.domElement);
    const scene = new T.Scene();
    scene.background = new T.Color(0xeef1f5);
    const camera = new T.PerspectiveCamera(35, 1, 0.05, 200);
    camera.up.set(0, 0, 1);
    const hemi = new T.HemisphereLight(0xffffff, 0x667788, 1.6);
    hemi.position.set(0, 0, 1);
    scene.add(hemi);
    const sun = new T.DirectionalLight(0xffffff, 1.8);
    sun.position.set(3, -4, 6);
    scene.add(sun);

    // Ground: a plane along the walk with a 1 m grid (0.5 m lines fainter), drawn as a
    // repeating texture: long grid lines that pass behind the camera are dropped by some
    // renderers (SwiftShader among them), triangles are clipped everywhere.
    const x0 = Math.floor(data.x_min) - 20;
    const x1 = Math.ceil(data.x_max) + 20;
    const gw = x1 - x0;
    const gh = 60;
    const tile = document.createElement('canvas');
    tile.width = tile.height = 256;
    const c2 = tile.getContext('2d');
    c2.fillStyle = '#d9dcd3';
    c2.fillRect(0, 0, 256, 256);
    c2.fillStyle = '#b9bdb2';
    c2.fillRect(127, 0, 2, 256);
    c2.fillRect(0, 127, 256, 2);
    c2.fillStyle = '#7f8577';
    c2.fillRect(0, 0, 4, 256);
    c2.fillRect(0, 0, 256, 4);
    const tex = new T.CanvasTexture(tile);
    tex.wrapS = tex.wrapT = T.RepeatWrapping;
    tex.repeat.set(gw, gh);
    tex.anisotropy = renderer.capabilities.getMaxAnisotropy();
    tex.colorSpace = T.SRGBColorSpace;
    const ground = new T.Mesh(new T.PlaneGeometry(gw, gh),
      new T.MeshStandardMaterial({ map: tex, roughness: 1 }));
    // Tile corners (the 1 m lines) on whole metres.
    ground.position.set(x0 + gw / 2, 0, 0);
    scene.add(ground);
    scene.fog = new T.Fog(0xeef1f5, 15, 45);

    // The segments: one group per segment, its parts as solids in the segment's frame.
    const groups = [];
    for (let s = 0; s < nseg; s++) {
      const g = new T.Group();
      scene.add(g);
      groups.push(g);
    }
    const Y = new T.Vector3(0, 1, 0);
    for (const p of data.parts) {
      const mat = new T.MeshStandardMaterial({ color: p.color, roughness: 0.6, metalness: 0.05 });
      let mesh;
      if (p.kind === 'capsule') {
        const a = new T.Vector3(...p.a);
        const b = new T.Vector3(...p.b);
        const d = b.clone().sub(a);
        const l = d.length();
        mesh = new T.Mesh(new T.CapsuleGeometry(p.r, Math.max(l, 1e-3), 6, 16), mat);
        mesh.position.copy(a.clone().add(b).multiplyScalar(0.5));
        if (l > 1e-9) mesh.quaternion.setFromUnitVectors(Y, d.normalize());
      } else if (p.kind === 'box') {
        mesh = new T.Mesh(new T.BoxGeometry(...p.size), mat);
        mesh.position.set(...p.c);
      } else {
        mesh = new T.Mesh(new T.SphereGeometry(p.r, 24, 16), mat);
        mesh.position.set(...p.c);
      }
      groups[p.seg].add(mesh);
    }

    // Ground reaction force arrows (1 m per 1000 N) and contact markers, one per foot.
    const arrows = [];
    const marks = [];
    for (let f = 0; f < 2; f++) {
      const a = new T.ArrowHelper(new T.Vector3(0, 0, 1), new T.Vector3(), 0.5,
        f === 0 ? 0xc0392b : 0x2e86c1, 0.07, 0.045);
      scene.add(a);
      arrows.push(a);
      const m = new T.Mesh(new T.SphereGeometry(0.025, 12, 8),
        new T.MeshStandardMaterial({ color: 0x222222 }));
      scene.add(m);
      marks.push(m);
    }

    // Cursors on the plots: a vertical line at the frame's gait phase (or time).
    const cursors = [];
    for (const svg of root.querySelectorAll('.vw-plots svg.plot')) {
      const line = document.createElementNS('http://www.w3.org/2000/svg', 'line');
      line.setAttribute('stroke', '#d62728');
      line.setAttribute('stroke-width', '1.5');
      line.setAttribute('y1', svg.dataset.top);
      line.setAttribute('y2', svg.dataset.bottom);
      svg.appendChild(line);
      cursors.push({ line, x0: +svg.dataset.x0, x1: +svg.dataset.x1, l: +svg.dataset.left, r: +svg.dataset.right });
    }

    const v3 = new T.Vector3();
    const q = new T.Quaternion();
    let target = new T.Vector3(0, 0, 0.9);
    function apply(i) {
      const P = data.pose;
      for (let s = 0; s < nseg; s++) {
        const o = (i * nseg + s) * 7;
        groups[s].position.set(P[o] / 1000, P[o + 1] / 1000, P[o + 2] / 1000);
        q.set(P[o + 4] / 10000, P[o + 5] / 10000, P[o + 6] / 10000, P[o + 3] / 10000).normalize();
        groups[s].quaternion.copy(q);
      }
      for (let f = 0; f < 2; f++) {
        const o = (i * 2 + f) * 6;
        const G = data.grf;
        v3.set(G[o + 3], G[o + 4], G[o + 5]);
        const mag = v3.length();
        const on = mag > 5;
        arrows[f].visible = on;
        marks[f].visible = on;
        if (on) {
          const origin = new T.Vector3(G[o] / 1000, G[o + 1] / 1000, G[o + 2] / 1000);
          arrows[f].position.copy(origin);
          arrows[f].setDirection(v3.clone().normalize());
          arrows[f].setLength(Math.max(mag / 1000, 0.08), 0.07, 0.045);
          marks[f].position.copy(origin);
        }
      }
      const t = data.t[i] / 1000;
      const ph = data.phase[i];
      readout.textContent = 't = ' + t.toFixed(3) + ' s / ' + data.duration_s.toFixed(3) + ' s' +
        (ph >= 0 ? '   gait cycle ' + (ph / 10).toFixed(0) + ' %' : '');
      const xv = data.x_kind === 'time' ? t : ph / 10;
      for (const c of cursors) {
        const show = data.x_kind === 'time' || ph >= 0;
        const px = c.l + (xv - c.x0) / (c.x1 - c.x0) * (c.r - c.l);
        c.line.setAttribute('x1', px);
        c.line.setAttribute('x2', px);
        c.line.setAttribute('visibility', show ? 'visible' : 'hidden');
      }
      scrub.value = String(i);
    }

    const offsets = {
      side: [0, -4.2, 0.45],
      oblique: [2.6, -3.3, 1.1],
      front: [4.2, 0, 0.45],
      top: [0.01, -0.5, 5.5],
    };
    function placeCamera() {
      if (followBox.checked) {
        target = new T.Vector3(groups[0].position.x, groups[0].position.y, 0.85);
      }
      const o = offsets[viewSel.value];
      camera.position.set(target.x + o[0], target.y + o[1], target.z + o[2]);
      camera.lookAt(target);
    }

    function resize() {
      const w = Math.max(200, box.clientWidth);
      const h = Math.max(200, box.clientHeight);
      renderer.setSize(w, h);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    }
    window.addEventListener('resize', resize);
    resize();

    let playing = true;
    let speed = 1;
    let simT = 0;
    let last = null;
    let frames = 0;
    play.addEventListener('click', () => {
      playing = !playing;
      play.textContent = playing ? 'pause' : 'play';
    });
    speedSel.addEventListener('change', () => { speed = +speedSel.value; });
    scrub.addEventListener('input', () => {
      playing = false;
      play.textContent = 'play';
      simT = data.t[+scrub.value] / 1000;
    });
    document.addEventListener('keydown', (e) => {
      if (e.code === 'Space' && e.target === document.body) {
        e.preventDefault();
        play.click();
      }
    });

    function frameAt(t) {
      // Frames are on the k / fps grid (the last one the walk's end).
      return Math.max(0, Math.min(n - 1, Math.round(t * fps)));
    }
    function status() {
      onStatus({ frames, duration_s: data.duration_s, segments: groups.length });
    }
    function tick(now) {
      if (last !== null && playing) {
        simT += (now - last) / 1000 * speed;
        if (simT > data.duration_s) simT = 0;
      }
      last = now;
      apply(frameAt(simT));
      placeCamera();
      renderer.render(scene, camera);
      frames++;
      if (frames === 3 || frames % 30 === 0) status();
      requestAnimationFrame(tick);
    }
    requestAnimationFrame(tick);
  }

  window.evobipedViewer = evobipedViewer;
})();
