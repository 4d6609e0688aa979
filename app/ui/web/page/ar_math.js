// The AR view's geometry: 4x4 matrices (column-major, as WebGL takes them), the rigid transform
// that best maps measured points onto known ones (Horn's quaternion method), and the geometry
// of the zones built from the dashboard's grid masks, in the robot frame (x, y on the table,
// z up, metres).
(function (root) {
  'use strict';

  // Column-major 4x4 from a rotation (row-major 3x3 array) and a translation.
  function rigid(R, t) {
    return [R[0], R[3], R[6], 0, R[1], R[4], R[7], 0, R[2], R[5], R[8], 0, t[0], t[1], t[2], 1];
  }

  function apply(m, p) {
    return [m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12],
            m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13],
            m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14]];
  }

  function multiply(a, b) {
    const out = new Array(16).fill(0);
    for (let c = 0; c < 4; ++c) {
      for (let r = 0; r < 4; ++r) {
        let s = 0;
        for (let k = 0; k < 4; ++k) s += a[k * 4 + r] * b[c * 4 + k];
        out[c * 4 + r] = s;
      }
    }
    return out;
  }

  // Robot frame (z up) to WebXR's (y up, -z ahead) before registration: the robot's base at
  // the origin, its x to the right, its y ahead.
  const ROBOT_TO_XR = rigid([1, 0, 0, 0, 0, 1, 0, -1, 0], [0, 0, 0]);

  // The eigenvector of the largest eigenvalue of a symmetric 4x4 matrix (Jacobi rotations).
  function largestEigenvector(A) {
    const a = A.map((row) => row.slice());
    const v = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
    for (let sweep = 0; sweep < 50; ++sweep) {
      let off = 0;
      for (let p = 0; p < 4; ++p) for (let q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
      if (off < 1e-18) break;
      for (let p = 0; p < 4; ++p) {
        for (let q = p + 1; q < 4; ++q) {
          if (Math.abs(a[p][q]) < 1e-15) continue;
          const theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
          const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
          const c = 1 / Math.sqrt(t * t + 1);
          const s = t * c;
          for (let k = 0; k < 4; ++k) {
            const akp = a[k][p], akq = a[k][q];
            a[k][p] = c * akp - s * akq;
            a[k][q] = s * akp + c * akq;
          }
          for (let k = 0; k < 4; ++k) {
            const apk = a[p][k], aqk = a[q][k];
            a[p][k] = c * apk - s * aqk;
            a[q][k] = s * apk + c * aqk;
          }
          for (let k = 0; k < 4; ++k) {
            const vkp = v[k][p], vkq = v[k][q];
            v[k][p] = c * vkp - s * vkq;
            v[k][q] = s * vkp + c * vkq;
          }
        }
      }
    }
    let best = 0;
    for (let i = 1; i < 4; ++i) if (a[i][i] > a[best][best]) best = i;
    return [v[0][best], v[1][best], v[2][best], v[3][best]];
  }

  // The rotation R and translation t with R * from[i] + t ≈ to[i] (least squares), and the RMS
  // residual [m]. Needs three points not on one line.
  function solveRigid(from, to) {
    const n = from.length;
    const mean = (ps) => [0, 1, 2].map((k) => ps.reduce((s, p) => s + p[k], 0) / n);
    const cf = mean(from), ct = mean(to);
    const S = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
    for (let i = 0; i < n; ++i) {
      for (let r = 0; r < 3; ++r) {
        for (let c = 0; c < 3; ++c) S[r][c] += (from[i][r] - cf[r]) * (to[i][c] - ct[c]);
      }
    }
    const [[xx, xy, xz], [yx, yy, yz], [zx, zy, zz]] = S;
    const N = [[xx + yy + zz, yz - zy, zx - xz, xy - yx],
               [yz - zy, xx - yy - zz, xy + yx, zx + xz],
               [zx - xz, xy + yx, -xx + yy - zz, yz + zy],
               [xy - yx, zx + xz, yz + zy, -xx - yy + zz]];
    const [w, x, y, z] = largestEigenvector(N);
    const R = [w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
               2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
               2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z];
    const rc = [R[0] * cf[0] + R[1] * cf[1] + R[2] * cf[2], R[3] * cf[0] + R[4] * cf[1] + R[5] * cf[2],
                R[6] * cf[0] + R[7] * cf[1] + R[8] * cf[2]];
    const t = [ct[0] - rc[0], ct[1] - rc[1], ct[2] - rc[2]];
    const m = rigid(R, t);
    let sq = 0;
    for (let i = 0; i < n; ++i) {
      const p = apply(m, from[i]);
      sq += (p[0] - to[i][0]) ** 2 + (p[1] - to[i][1]) ** 2 + (p[2] - to[i][2]) ** 2;
    }
    return {R, t, matrix: m, rms: Math.sqrt(sq / n)};
  }

  // The cell edges between a cell in `mask` and one outside (or the grid's edge), as segments
  // [x0, y0, x1, y1] in the robot frame.
  function borderSegments(mask, g) {
    const {width: w, height: h, origin_x: ox, origin_y: oy, cell_size: cs} = g;
    const at = (ix, iy) => ix >= 0 && iy >= 0 && ix < w && iy < h && mask[iy * w + ix];
    const out = [];
    for (let iy = 0; iy < h; ++iy) {
      for (let ix = 0; ix < w; ++ix) {
        if (!mask[iy * w + ix]) continue;
        const x0 = ox + ix * cs, x1 = x0 + cs, y0 = oy + iy * cs, y1 = y0 + cs;
        if (!at(ix - 1, iy)) out.push([x0, y0, x0, y1]);
        if (!at(ix + 1, iy)) out.push([x1, y0, x1, y1]);
        if (!at(ix, iy - 1)) out.push([x0, y0, x1, y0]);
        if (!at(ix, iy + 1)) out.push([x0, y1, x1, y1]);
      }
    }
    return out;
  }

  // A wall over each segment from z0 to z1: two triangles, robot frame.
  function fenceTriangles(segments, z0, z1) {
    const v = new Float32Array(segments.length * 18);
    let k = 0;
    for (const [x0, y0, x1, y1] of segments) {
      for (const p of [[x0, y0, z0], [x1, y1, z0], [x1, y1, z1], [x0, y0, z0], [x1, y1, z1],
                       [x0, y0, z1]]) {
        v[k++] = p[0]; v[k++] = p[1]; v[k++] = p[2];
      }
    }
    return v;
  }

  // The segments as lines at height z.
  function lines(segments, z) {
    const v = new Float32Array(segments.length * 6);
    let k = 0;
    for (const [x0, y0, x1, y1] of segments) {
      v[k++] = x0; v[k++] = y0; v[k++] = z; v[k++] = x1; v[k++] = y1; v[k++] = z;
    }
    return v;
  }

  // A disc of triangles around (x, y) at height z.
  function disc(x, y, r, z, sides) {
    const v = new Float32Array(sides * 9);
    for (let i = 0; i < sides; ++i) {
      const a0 = (2 * Math.PI * i) / sides, a1 = (2 * Math.PI * (i + 1)) / sides;
      v.set([x, y, z, x + r * Math.cos(a0), y + r * Math.sin(a0), z,
             x + r * Math.cos(a1), y + r * Math.sin(a1), z], i * 9);
    }
    return v;
  }

  root.cellguardARMath = {rigid, apply, multiply, ROBOT_TO_XR, solveRigid, borderSegments,
                          fenceTriangles, lines, disc};
})(typeof window !== 'undefined' ? window : this);
