// A minimal mesh viewer of our own, not marchlab's renderer: WebGL2 rasterises the exported
// triangles (vertex colours, normals from the triangles, one light) on a blank page, so a
// mesh can be looked at as another program would show it.

import type { Page } from '@playwright/test';

export interface ViewedMesh {
  positions: Float32Array;
  indices: Uint32Array;
  colors: Float32Array;
}

const base64 = (array: ArrayBufferView): string =>
  Buffer.from(array.buffer, array.byteOffset, array.byteLength).toString('base64');

/** Draws the mesh, seen from `eye` (a direction from its centre), and returns the PNG. */
export async function viewMesh(page: Page, mesh: ViewedMesh, eye: [number, number, number]): Promise<Buffer> {
  // A blank page of its own: none of the app's code, nor its content security policy.
  await page.goto('about:blank');
  await page.setContent('<canvas width="640" height="480"></canvas>');
  await page.evaluate(
    ({ positions64, indices64, colors64, eye }) => {
      const decode = (text: string) => Uint8Array.from(atob(text), (c) => c.charCodeAt(0)).buffer;
      const positions = new Float32Array(decode(positions64));
      const indices = new Uint32Array(decode(indices64));
      const colors = new Float32Array(decode(colors64));
      // Normals: the sum of the faces' (area-weighted) normals at each vertex.
      const normals = new Float32Array(positions.length);
      const low = [Infinity, Infinity, Infinity];
      const high = [-Infinity, -Infinity, -Infinity];
      for (let i = 0; i < positions.length; i++) {
        low[i % 3] = Math.min(low[i % 3]!, positions[i]!);
        high[i % 3] = Math.max(high[i % 3]!, positions[i]!);
      }
      for (let t = 0; t < indices.length; t += 3) {
        const [a, b, c] = [indices[t]! * 3, indices[t + 1]! * 3, indices[t + 2]! * 3];
        const u = [0, 1, 2].map((k) => positions[b + k]! - positions[a + k]!);
        const w = [0, 1, 2].map((k) => positions[c + k]! - positions[a + k]!);
        const n = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
        for (const v of [a, b, c]) for (let k = 0; k < 3; k++) normals[v + k]! += n[k]!;
      }
      const centre = [0, 1, 2].map((k) => (low[k]! + high[k]!) / 2);
      const radius = Math.hypot(...[0, 1, 2].map((k) => high[k]! - low[k]!)) / 2;
      const canvas = document.querySelector('canvas')!;
      const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true })!;
      const shader = (type: number, source: string) => {
        const s = gl.createShader(type)!;
        gl.shaderSource(s, source);
        gl.compileShader(s);
        return s;
      };
      const program = gl.createProgram()!;
      gl.attachShader(
        program,
        shader(
          gl.VERTEX_SHADER,
          `#version 300 es
          in vec3 position; in vec3 normal; in vec3 color;
          uniform mat4 viewProjection; out vec3 vNormal; out vec3 vColor;
          void main() { vNormal = normal; vColor = color; gl_Position = viewProjection * vec4(position, 1.0); }`,
        ),
      );
      gl.attachShader(
        program,
        shader(
          gl.FRAGMENT_SHADER,
          `#version 300 es
          precision highp float; in vec3 vNormal; in vec3 vColor; uniform vec3 light; out vec4 outColor;
          void main() {
            float lit = 0.25 + 0.75 * max(dot(normalize(vNormal), light), 0.0);
            outColor = vec4(pow(vColor * lit, vec3(1.0 / 2.2)), 1.0);
          }`,
        ),
      );
      gl.linkProgram(program);
      gl.useProgram(program);
      for (const [name, data] of [
        ['position', positions],
        ['normal', normals],
        ['color', colors],
      ] as const) {
        gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
        gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
        const location = gl.getAttribLocation(program, name);
        gl.enableVertexAttribArray(location);
        gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
      }
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, gl.createBuffer());
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
      // Look at the centre from 3 radii away along `eye`, y up, 35° of vertical field.
      const length = Math.hypot(...eye);
      const from = eye.map((e, k) => centre[k]! + (e / length) * radius * 3);
      const unit = (v: number[]) => v.map((x) => x / Math.hypot(...v));
      const cross = (a: number[], b: number[]) => [
        a[1]! * b[2]! - a[2]! * b[1]!,
        a[2]! * b[0]! - a[0]! * b[2]!,
        a[0]! * b[1]! - a[1]! * b[0]!,
      ];
      const forward = unit(centre.map((c, k) => c - from[k]!));
      const right = unit(cross(forward, [0, 1, 0]));
      const up = cross(right, forward);
      const back = forward.map((x) => -x);
      const viewRow = (axis: number[]) => [...axis, -axis.reduce((sum, a, k) => sum + a * from[k]!, 0)];
      const focal = 1 / Math.tan((35 * Math.PI) / 360);
      const aspect = canvas.width / canvas.height;
      const [near, far] = [radius, radius * 6];
      const depth = viewRow(back).map(
        (x, k) => x * ((far + near) / (near - far)) + (k === 3 ? (2 * far * near) / (near - far) : 0),
      );
      // The projection times the view, by rows: OpenGL's perspective and look-at.
      const rows = [
        viewRow(right).map((x) => (x * focal) / aspect),
        viewRow(up).map((x) => x * focal),
        depth,
        viewRow(back).map((x) => -x),
      ];
      const matrix = new Float32Array(16);
      for (let row = 0; row < 4; row++) for (let col = 0; col < 4; col++) matrix[col * 4 + row] = rows[row]![col]!;
      gl.uniformMatrix4fv(gl.getUniformLocation(program, 'viewProjection'), false, matrix);
      const light = [0.4, 0.8, 0.45].map((x, _, all) => x / Math.hypot(...all));
      gl.uniform3fv(gl.getUniformLocation(program, 'light'), light);
      gl.enable(gl.DEPTH_TEST);
      gl.enable(gl.CULL_FACE);
      gl.viewport(0, 0, canvas.width, canvas.height);
      gl.clearColor(0.93, 0.94, 0.96, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      gl.drawElements(gl.TRIANGLES, indices.length, gl.UNSIGNED_INT, 0);
      gl.finish();
    },
    { positions64: base64(mesh.positions), indices64: base64(mesh.indices), colors64: base64(mesh.colors), eye },
  );
  return page.locator('canvas').screenshot();
}
