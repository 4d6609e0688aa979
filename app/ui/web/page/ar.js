// cellguard's AR view (/ar, docs/operator-ui.md): a WebXR immersive-ar session that draws the
// danger zone's border as a fence, the robot zone, the regions waiting for CONFIRM and the
// virtual buttons, from the dashboard's live snapshots (/ws), placed in the room by touching
// markers at known robot coordinates. Plain WebGL; nothing here sends a command.
(function (root) {
  'use strict';

  const M = root.cellguardARMath;
  const $ = (id) => document.getElementById(id);
  const FENCE_HEIGHT = 1.0;  // [m] above the table
  const STATE_RGBA = {
    RUN: [0.18, 0.62, 0.27, 0.45],
    HALT: [0.84, 0.18, 0.18, 0.55],
    WAIT_CONFIRM: [0.94, 0.55, 0.0, 0.55],
    STOP: [0.55, 0.14, 0.14, 0.6],
    FAULT: [0.61, 0.21, 0.71, 0.6],
  };
  const LOOK_RGBA = {
    idle: [0.6, 0.65, 0.7, 0.6],
    touched: [1.0, 0.83, 0.23, 0.85],
    held: [0.94, 0.55, 0.0, 0.9],
    obstructed: [0.61, 0.21, 0.71, 0.9],
    fired: [0.18, 0.62, 0.27, 0.95],
  };

  const ar = {
    cell: null,
    frame: null,      // the latest frame message
    frames: 0,        // frame messages received
    xrFrames: 0,      // XR frames drawn
    session: null,
    mode: '',
    robotToXr: M.ROBOT_TO_XR.slice(),
    markers: [],      // robot coordinates to touch
    touched: [],      // XR positions touched so far
    registration: null,
    geometry: null,   // {fence, fenceFrame, ...} robot frame, as uploaded
    controller: null, // the latest controller position [XR]
  };
  root.cellguardAR = ar;

  // The markers to touch, numbered 1..4 as the projector draws them: the server's (the cell
  // message's "markers", robot x, y, z [m]). A server or recording without them: the server's
  // rule without a projector, the corners of a square 0.4 m around the robot base, kept 5 cm
  // inside the grid.
  function markersFor(cell) {
    if (Array.isArray(cell.markers) && cell.markers.length >= 3) {
      return cell.markers.map((m) => [m.x, m.y, m.z]);
    }
    const g = cell.grid;
    const clamp = (v, lo, hi) => Math.min(Math.max(v, lo + 0.05), hi - 0.05);
    const x1 = g.origin_x + g.width * g.cell_size, y1 = g.origin_y + g.height * g.cell_size;
    return [[-0.4, -0.4], [0.4, -0.4], [0.4, 0.4], [-0.4, 0.4]].map(
      ([x, y]) => [clamp(x, g.origin_x, x1), clamp(y, g.origin_y, y1), cell.table_height]);
  }

  function showMarkers() {
    const ol = $('markers');
    ol.textContent = '';
    ar.markers.forEach((m, i) => {
      const li = document.createElement('li');
      li.textContent = `x ${m[0].toFixed(2)} m, y ${m[1].toFixed(2)} m` +
                       (i < ar.touched.length ? ' ✓' : i === ar.touched.length ? ' ← next' : '');
      ol.appendChild(li);
    });
  }

  // The geometry of a frame, robot frame: the fence over Z_d's border, lines, discs.
  function build(f) {
    const d = root.cellguardTopView.decode(ar.cell, f);
    const z = ar.cell.table_height;
    const fenceSegments = M.borderSegments(d.danger, d.grid);
    const confirmFill = [];
    const confirmLines = [];
    for (const r of d.confirm) {
      const segs = M.borderSegments(r.cells, d.grid);
      confirmLines.push(M.lines(segs, z + 0.01));
      if (r.pressed) confirmFill.push(M.fenceTriangles(segs, z, z + 0.05));
    }
    const buttons = ar.cell.buttons.map((b, i) => ({
      verts: M.disc(b.x, b.y, b.radius, z + 0.005, 24),
      rgba: LOOK_RGBA[(f.buttons[i] || {}).look] || LOOK_RGBA.idle,
    }));
    return {
      frame: f.frame,
      state: f.state,
      fenceSegments,
      fence: M.fenceTriangles(fenceSegments, z, z + FENCE_HEIGHT),
      fenceTop: M.lines(fenceSegments, z + FENCE_HEIGHT),
      robot: M.lines(M.borderSegments(d.robot, d.grid), z + 0.01),
      confirmLines,
      confirmFill,
      buttons,
    };
  }

  function onFrame(f) {
    ar.frame = f;
    ++ar.frames;
    ar.geometry = build(f);
    const state = $('state');
    state.textContent = f.state;
    const c = STATE_RGBA[f.state] || STATE_RGBA.HALT;
    state.style.background = `rgb(${c[0] * 255}, ${c[1] * 255}, ${c[2] * 255})`;
    state.className = 'state ' + f.state;
    $('reasons').textContent = f.reasons.length ? f.reasons.join(', ') : 'the robot may move';
  }

  function connect() {
    const ws = new WebSocket((location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws');
    ws.onopen = () => { $('connection').textContent = 'connected'; };
    ws.onmessage = (ev) => {
      const m = JSON.parse(ev.data);
      if (m.type === 'cell') {
        ar.cell = m;
        ar.markers = markersFor(m);
        showMarkers();
      } else if (m.type === 'frame' && ar.cell) {
        onFrame(m);
        ws.send('{"type":"ack"}');
      }
    };
    ws.onclose = () => {
      $('connection').textContent = 'disconnected: reconnecting';
      setTimeout(connect, 1000);
    };
  }

  // --- WebGL ---------------------------------------------------------------------------------

  const VS = 'attribute vec3 p; uniform mat4 mvp; void main() { gl_Position = mvp * vec4(p, 1.0); }';
  const FS = 'precision mediump float; uniform vec4 rgba; void main() { gl_FragColor = rgba; }';

  function program(gl) {
    const make = (type, src) => {
      const s = gl.createShader(type);
      gl.shaderSource(s, src);
      gl.compileShader(s);
      return s;
    };
    const p = gl.createProgram();
    gl.attachShader(p, make(gl.VERTEX_SHADER, VS));
    gl.attachShader(p, make(gl.FRAGMENT_SHADER, FS));
    gl.linkProgram(p);
    return {p, pos: gl.getAttribLocation(p, 'p'), mvp: gl.getUniformLocation(p, 'mvp'),
            rgba: gl.getUniformLocation(p, 'rgba'), buffer: gl.createBuffer()};
  }

  function drawArray(gl, prog, verts, mode, rgba) {
    if (!verts || !verts.length) return;
    gl.bindBuffer(gl.ARRAY_BUFFER, prog.buffer);
    gl.bufferData(gl.ARRAY_BUFFER, verts, gl.DYNAMIC_DRAW);
    gl.enableVertexAttribArray(prog.pos);
    gl.vertexAttribPointer(prog.pos, 3, gl.FLOAT, false, 0, 0);
    gl.uniform4fv(prog.rgba, rgba);
    gl.drawArrays(mode, 0, verts.length / 3);
  }

  function drawScene(gl, prog, viewProjection) {
    const g = ar.geometry;
    if (!g) return;
    gl.uniformMatrix4fv(prog.mvp, false, M.multiply(viewProjection, ar.robotToXr));
    const fence = STATE_RGBA[g.state] || STATE_RGBA.HALT;
    drawArray(gl, prog, g.fence, gl.TRIANGLES, fence);
    drawArray(gl, prog, g.fenceTop, gl.LINES, [fence[0], fence[1], fence[2], 1]);
    drawArray(gl, prog, g.robot, gl.LINES, [0.11, 0.49, 0.84, 1]);
    for (const l of g.confirmLines) drawArray(gl, prog, l, gl.LINES, [0.94, 0.55, 0, 1]);
    for (const f of g.confirmFill) drawArray(gl, prog, f, gl.TRIANGLES, [0.94, 0.55, 0, 0.6]);
    for (const b of g.buttons) drawArray(gl, prog, b.verts, gl.TRIANGLES, b.rgba);
  }

  // --- the XR session ------------------------------------------------------------------------

  function onSelect() {
    if (!ar.controller || ar.touched.length >= ar.markers.length) return;
    ar.touched.push(ar.controller.slice());
    if (ar.touched.length >= 3) {
      const from = ar.markers.slice(0, ar.touched.length);
      ar.registration = M.solveRigid(from, ar.touched);
      ar.robotToXr = ar.registration.matrix;
      $('residual').textContent = (ar.registration.rms * 1000).toFixed(1) + ' mm over ' +
                                  ar.touched.length + ' markers';
    }
    showMarkers();
  }

  async function enter() {
    const gl = $('gl').getContext('webgl', {xrCompatible: true, alpha: true});
    const session = await navigator.xr.requestSession('immersive-ar',
                                                      {optionalFeatures: ['local-floor']});
    ar.session = session;
    ar.mode = 'immersive-ar';
    await gl.makeXRCompatible();
    session.updateRenderState({baseLayer: new XRWebGLLayer(session, gl)});
    let space;
    try {
      space = await session.requestReferenceSpace('local-floor');
    } catch (e) {
      space = await session.requestReferenceSpace('local');
    }
    const prog = program(gl);
    session.addEventListener('select', onSelect);
    session.addEventListener('end', () => { ar.session = null; });
    const onXRFrame = (t, frame) => {
      session.requestAnimationFrame(onXRFrame);
      for (const source of session.inputSources) {
        // The ray's origin is the controller's tip: the point that touches a marker.
        if (!source.targetRaySpace || source.handedness === 'left') continue;
        const pose = frame.getPose(source.targetRaySpace, space);
        if (pose) {
          const p = pose.transform.position;
          ar.controller = [p.x, p.y, p.z];
        }
      }
      const viewer = frame.getViewerPose(space);
      const layer = session.renderState.baseLayer;
      gl.bindFramebuffer(gl.FRAMEBUFFER, layer.framebuffer);
      gl.clearColor(0, 0, 0, 0);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      if (!viewer) return;
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
      gl.useProgram(prog.p);
      for (const view of viewer.views) {
        const vp = layer.getViewport(view);
        gl.viewport(vp.x, vp.y, vp.width, vp.height);
        drawScene(gl, prog, M.multiply(Array.from(view.projectionMatrix),
                                       Array.from(view.transform.inverse.matrix)));
      }
      ++ar.xrFrames;
    };
    session.requestAnimationFrame(onXRFrame);
  }

  async function init() {
    $('reset').addEventListener('click', () => {
      ar.touched = [];
      ar.registration = null;
      ar.robotToXr = M.ROBOT_TO_XR.slice();
      $('residual').textContent = 'not registered (robot base at the origin)';
      showMarkers();
    });
    const ok = navigator.xr && (await navigator.xr.isSessionSupported('immersive-ar'));
    $('xr-support').textContent = ok ? 'immersive-ar supported' :
      'this browser has no WebXR immersive-ar (use a headset or phone browser)';
    $('enter').disabled = !ok;
    $('enter').addEventListener('click', () => enter().catch((e) => {
      $('xr-support').textContent = 'could not start AR: ' + e.message;
    }));
    connect();
  }
  init();
})(window);
