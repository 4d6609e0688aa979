// cellguard's top view of the cell, drawn on a canvas from the dashboard's messages
// (app/ui/web/frame_json.hpp): the height map in grey, the robot zone Z_r, the danger zone Z_d
// with its border, the changes, the cells the arm hides, the regions waiting for CONFIRM, the
// change clusters and the virtual buttons with their look. Robot frame: x to the right, y up.
(function (root) {
  'use strict';

  // Run lengths (alternating, zeros first) to one byte per cell.
  function decodeRuns(runs, n) {
    const out = new Uint8Array(n);
    let i = 0;
    let v = 0;
    for (const r of runs) {
      if (v) out.fill(1, i, Math.min(n, i + r));
      i += r;
      v ^= 1;
    }
    return out;
  }

  // Base64 heights to bytes (255: unseen).
  function decodeBytes(b64) {
    const s = root.atob(b64);
    const out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
    return out;
  }

  // Everything a view needs of a frame message, decoded once.
  function decode(cell, f) {
    const g = cell.grid;
    const n = g.width * g.height;
    return {
      grid: g,
      danger: decodeRuns(f.masks.danger, n),
      robot: decodeRuns(f.masks.robot, n),
      changes: decodeRuns(f.masks.changes, n),
      hidden: decodeRuns(f.masks.hidden, n),
      heights: decodeBytes(f.heights.data),
      confirm: f.confirm.map((r) => ({pressed: r.pressed, cells: decodeRuns(r.cells, n)})),
    };
  }

  const LOOK_COLOURS = {
    idle: '#9aa5b1',
    touched: '#ffd43b',
    held: '#f08c00',
    obstructed: '#9c36b5',
    fired: '#2f9e44',
  };

  // The grid as an image, one pixel per cell, row iy = 0 at the bottom.
  function gridImage(d) {
    const {width: w, height: h} = d.grid;
    const img = new ImageData(w, h);
    const px = img.data;
    for (let iy = 0; iy < h; ++iy) {
      for (let ix = 0; ix < w; ++ix) {
        const c = iy * w + ix;
        const p = ((h - 1 - iy) * w + ix) * 4;
        const q = d.heights[c];
        // The table (byte 20) mid grey, 1 m above it white; unseen dark violet.
        let r, gg, b;
        if (q === 255) {
          r = 60; gg = 40; b = 70;
        } else {
          const v = Math.max(0, Math.min(255, 110 + (q - 20) * 1.45));
          r = gg = b = v;
        }
        if (d.robot[c]) { r = r * 0.55; gg = gg * 0.6; b = b * 0.55 + 110; }
        else if (d.danger[c]) { r = r * 0.6 + 100; gg = gg * 0.6; b = b * 0.6; }
        if (d.hidden[c]) { r *= 0.6; gg *= 0.6; b = b * 0.6 + 50; }
        if (d.changes[c]) { r = 255; gg = 170; b = 0; }
        px[p] = r; px[p + 1] = gg; px[p + 2] = b; px[p + 3] = 255;
      }
    }
    return img;
  }

  // The border of a mask: the cell edges between a cell in it and one outside.
  function border(ctx, mask, w, h, s) {
    ctx.beginPath();
    const at = (ix, iy) => ix >= 0 && iy >= 0 && ix < w && iy < h && mask[iy * w + ix];
    for (let iy = 0; iy < h; ++iy) {
      for (let ix = 0; ix < w; ++ix) {
        if (!mask[iy * w + ix]) continue;
        const x0 = ix * s, x1 = x0 + s, y1 = (h - iy) * s, y0 = y1 - s;
        if (!at(ix - 1, iy)) { ctx.moveTo(x0, y0); ctx.lineTo(x0, y1); }
        if (!at(ix + 1, iy)) { ctx.moveTo(x1, y0); ctx.lineTo(x1, y1); }
        if (!at(ix, iy + 1)) { ctx.moveTo(x0, y0); ctx.lineTo(x1, y0); }
        if (!at(ix, iy - 1)) { ctx.moveTo(x0, y1); ctx.lineTo(x1, y1); }
      }
    }
    ctx.stroke();
  }

  // Draws the decoded frame `d` of message `f` on `canvas`, `s` pixels per cell.
  function draw(canvas, cell, f, d, s) {
    const {width: w, height: h, origin_x: ox, origin_y: oy, cell_size: cs} = d.grid;
    if (canvas.width !== w * s || canvas.height !== h * s) {
      canvas.width = w * s;
      canvas.height = h * s;
    }
    const ctx = canvas.getContext('2d');
    const off = document.createElement('canvas');
    off.width = w;
    off.height = h;
    off.getContext('2d').putImageData(gridImage(d), 0, 0);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(off, 0, 0, w * s, h * s);
    const toPx = (x, y) => [((x - ox) / cs) * s, h * s - ((y - oy) / cs) * s];

    ctx.lineWidth = Math.max(1, s / 2);
    ctx.strokeStyle = '#1c7ed6';
    border(ctx, d.robot, w, h, s);
    ctx.lineWidth = Math.max(2, s * 0.75);
    ctx.strokeStyle = '#e03131';
    border(ctx, d.danger, w, h, s);
    for (const r of d.confirm) {
      ctx.strokeStyle = '#f08c00';
      ctx.lineWidth = Math.max(2, s * 0.75);
      if (r.pressed) {
        ctx.fillStyle = 'rgba(240, 140, 0, 0.6)';
        for (let c = 0; c < r.cells.length; ++c) {
          if (r.cells[c]) ctx.fillRect((c % w) * s, (h - 1 - Math.floor(c / w)) * s, s, s);
        }
      }
      border(ctx, r.cells, w, h, s);
    }
    drawClusters(ctx, f, toPx, s);
    drawButtons(ctx, cell, f, toPx, s, cs);
    // The robot's base: the origin of its frame.
    const [bx, by] = toPx(0, 0);
    ctx.strokeStyle = '#000';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(bx - 8, by); ctx.lineTo(bx + 8, by); ctx.moveTo(bx, by - 8); ctx.lineTo(bx, by + 8);
    ctx.stroke();
  }

  function drawClusters(ctx, f, toPx, s) {
    ctx.font = Math.max(11, 3 * s) + 'px sans-serif';
    ctx.textAlign = 'left';
    for (const c of f.clusters) {
      const [x, y] = toPx(c.x, c.y);
      ctx.strokeStyle = c.in_danger ? '#c92a2a' : c.robot_zone_only ? '#1c7ed6' : '#222';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(x, y, Math.max(5, 2 * s), 0, 2 * Math.PI);
      ctx.stroke();
      ctx.fillStyle = ctx.strokeStyle;
      ctx.fillText((c.top * 100).toFixed(0) + ' cm' + (c.still ? ' still' : ''), x + 3 * s, y + 4);
    }
  }

  function drawButtons(ctx, cell, f, toPx, s, cs) {
    ctx.textAlign = 'center';
    ctx.font = 'bold ' + Math.max(9, 2 * s) + 'px sans-serif';
    cell.buttons.forEach((b, i) => {
      const look = f.buttons[i] ? f.buttons[i].look : 'idle';
      const [x, y] = toPx(b.x, b.y);
      const r = (b.radius / cs) * s;
      ctx.fillStyle = LOOK_COLOURS[look] || LOOK_COLOURS.idle;
      ctx.globalAlpha = look === 'idle' ? 0.35 : 0.8;
      ctx.beginPath();
      ctx.arc(x, y, r, 0, 2 * Math.PI);
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.strokeStyle = b.kind === 'stop' ? '#c92a2a' : '#333';
      ctx.lineWidth = 2;
      ctx.stroke();
      // Labels on three rows (below, above, further below), so that buttons side by side stay
      // legible.
      ctx.fillStyle = '#111';
      const size = Math.max(9, 2 * s);
      const dy = [r + size + 2, -(r + 4), r + 2 * size + 4][i % 3];
      ctx.fillText(b.name.toUpperCase(), x, y + dy);
    });
  }

  root.cellguardTopView = {decode, decodeRuns, decodeBytes, draw, LOOK_COLOURS};
})(typeof window !== 'undefined' ? window : this);
