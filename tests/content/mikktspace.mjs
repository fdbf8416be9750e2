// mikktspace.mjs TOOLS MESHES.json: Pace's generated tangents (pace-tangent-meshes) against
// MikkTSpace's (the reference, as glTF-Transform's `tangents` runs it: the mikktspace package
// under TOOLS/node_modules), corner by corner. Prints each mesh's largest angle between the two
// tangents, and the corners whose bitangent signs differ; exits 1 past 1 degree or on any
// differing sign, at corners of triangles with area in texture space (MikkTSpace gives the
// corners of a triangle without one a tangent of its own choosing).
import fs from 'fs';
import path from 'path';
import { createRequire } from 'module';

const [tools, file] = process.argv.slice(2);
const mikk = createRequire(path.resolve(tools) + '/')('mikktspace');
let bad = 0;
for (const mesh of JSON.parse(fs.readFileSync(file, 'utf8'))) {
    const c = mesh.corners, n = c.length;
    const pos = new Float32Array(n * 3), nrm = new Float32Array(n * 3), uv = new Float32Array(n * 2);
    c.forEach((k, i) => { pos.set(k.slice(0, 3), 3 * i); nrm.set(k.slice(3, 6), 3 * i); uv.set(k.slice(6, 8), 2 * i); });
    const ref = mikk.generateTangents(pos, nrm, uv);
    let worst = 0, signs = 0, compared = 0;
    for (let t = 0; t < n; t += 3) {
        const [a, b, d] = [c[t], c[t + 1], c[t + 2]];
        const area = (b[6] - a[6]) * (d[7] - a[7]) - (d[6] - a[6]) * (b[7] - a[7]);
        if (Math.abs(area) < 1e-12) continue;
        for (let k = t; k < t + 3; ++k) {
            const p = c[k].slice(8, 11), r = [ref[4 * k], ref[4 * k + 1], ref[4 * k + 2]];
            const dot = p[0] * r[0] + p[1] * r[1] + p[2] * r[2];
            const len = Math.hypot(...p) * Math.hypot(...r);
            const angle = Math.acos(Math.min(1, Math.max(-1, dot / len))) * 180 / Math.PI;
            worst = Math.max(worst, angle);
            if (Math.sign(c[k][11]) !== Math.sign(ref[4 * k + 3])) ++signs;
            ++compared;
        }
    }
    const ok = worst <= 1 && signs === 0;
    if (!ok) ++bad;
    console.log(`${mesh.name}: ${compared} corners, largest angle to MikkTSpace ${worst.toFixed(4)} degrees, ${signs} signs differ${ok ? '' : ' FAIL'}`);
}
process.exit(bad ? 1 : 0);
