// The 3-D view: the shaded GLB mesh (coloured by a map of samples: deviation, curvature; or zebra stripes),
// its wireframe, the control net, the isoparametric lines and the patch boundaries, in the model's own (Z-up)
// coordinates; a model's meshes per body and face; picking of meshes and points.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { BODY_NODE, FACE_FIELD } from './model.js';

export const BACKGROUND = 0x20242c;
const SURFACE = 0xb8c4d6;
const NET = 0xff8a3d;
const ISO = 0x1b2a4a;
const BOUNDARY = 0xe8414f;
const PICKED = 0x4a3a00; // the emissive glow of the picked face (or body)
const WIRE = 0x00b4d8; // the mesh's edges
const MARKER = 0xffe14d; // the picked point
const ZEBRA_STRIPES = 14; // stripes across the reflected half-sphere
const CLICK_SLOP = 4; // pixels a click may move and still pick (more is an orbit)

/** A mesh material of the shaded surface. */
function surfaceMaterial() {
  return new THREE.MeshStandardMaterial({
    color: SURFACE,
    side: THREE.DoubleSide,
    metalness: 0.05,
    roughness: 0.6,
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
  });
}

/** The GLB names of an object and its ancestors (the original node names, then three's mesh names). */
function namesUp(object, parser) {
  const names = [];
  for (let o = object; o; o = o.parent) {
    if (o.userData && o.userData.name) names.push(o.userData.name);
    const assoc = parser.associations.get(o);
    if (assoc && assoc.meshes !== undefined) {
      const def = parser.json.meshes[assoc.meshes];
      if (def && def.name) names.push(def.name);
    }
  }
  return names;
}

/** The RGB in [0, 1] of a GLB material's base colour factor, or null when the file gives none. */
function gltfRGB(material, parser) {
  const assoc = material && parser.associations.get(material);
  if (!assoc || assoc.materials === undefined) return null;
  const def = parser.json.materials[assoc.materials];
  const factor = def && def.pbrMetallicRoughness && def.pbrMetallicRoughness.baseColorFactor;
  return Array.isArray(factor) ? factor.slice(0, 3) : null;
}

/** A line material drawn slightly in front of the surface (and boundaries in front of iso lines). */
function lineMaterial(colour, bias) {
  const material = new THREE.LineBasicMaterial({ color: colour });
  material.onBeforeCompile = (shader) => {
    shader.vertexShader = shader.vertexShader.replace(
      '#include <project_vertex>',
      `#include <project_vertex>\n\tgl_Position.z -= ${bias.toFixed(6)} * gl_Position.w;`,
    );
  };
  material.customProgramCacheKey = () => `line-bias-${bias}`;
  return material;
}

/** Zebra stripes: black and white bands of the environment reflected by the normal (view space), so that
 * a kink in the bands shows a tangent discontinuity and a kink in their width a curvature one. */
function zebraMaterial() {
  return new THREE.ShaderMaterial({
    side: THREE.DoubleSide,
    polygonOffset: true,
    polygonOffsetFactor: 1,
    polygonOffsetUnits: 1,
    uniforms: { stripes: { value: ZEBRA_STRIPES } },
    vertexShader: `
      varying vec3 vNormal;
      varying vec3 vView;
      void main() {
        vec4 mv = modelViewMatrix * vec4(position, 1.0);
        vNormal = normalize(normalMatrix * normal);
        vView = -mv.xyz;
        gl_Position = projectionMatrix * mv;
      }`,
    fragmentShader: `
      uniform float stripes;
      varying vec3 vNormal;
      varying vec3 vView;
      void main() {
        vec3 n = normalize(vNormal);
        if (!gl_FrontFacing) n = -n;
        vec3 r = reflect(-normalize(vView), n);
        float band = fract(stripes * (asin(clamp(r.y, -1.0, 1.0)) / 3.14159265 + 0.5));
        float c = band < 0.5 ? 0.06 : 0.96;
        gl_FragColor = vec4(vec3(c), 1.0);
      }`,
  });
}

/**
 * The nearest of a set of points, by a uniform grid of buckets (about one point per cell): O(1) per query for
 * samples spread over a surface, so that colouring a large mesh stays linear in its vertices.
 */
export class Nearest {
  /** `points`: flat x, y, z coordinates (a Float64Array of an Arrow answer's column) or [[x, y, z], ...]. */
  constructor(points) {
    const xyz = ArrayBuffer.isView(points) ? points : Float64Array.from(points.flat());
    this.xyz = xyz;
    this.count = Math.floor(xyz.length / 3);
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (let k = 0; k < 3 * this.count; k += 1) {
      const j = k % 3;
      lo[j] = Math.min(lo[j], xyz[k]);
      hi[j] = Math.max(hi[j], xyz[k]);
    }
    const span = hi.map((h, j) => Math.max(h - lo[j], 0));
    const diag = Math.hypot(...span) || 1;
    // cells of about one point each on a surface (points ~ area / cell^2)
    const cell = Math.max(diag / Math.max(1, Math.sqrt(this.count)), diag * 1e-6);
    this.lo = lo;
    this.cell = cell;
    this.dims = span.map((x) => Math.max(1, Math.floor(x / cell) + 1));
    this.buckets = new Map();
    for (let k = 0; k < this.count; k += 1) {
      const key = this.key(this.index(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]));
      const b = this.buckets.get(key);
      if (b) b.push(k);
      else this.buckets.set(key, [k]);
    }
  }

  index(x, y, z) {
    return [x, y, z].map((c, j) => Math.min(this.dims[j] - 1, Math.max(0, Math.floor((c - this.lo[j]) / this.cell))));
  }

  key([i, j, k]) {
    return (i * this.dims[1] + j) * this.dims[2] + k;
  }

  /** The index of the point nearest (x, y, z), or -1 when there are none. */
  query(x, y, z) {
    if (!this.count) return -1;
    const c = this.index(x, y, z);
    let best = -1;
    let bestD = Infinity;
    const maxR = Math.max(...this.dims);
    for (let r = 0; r <= maxR; r += 1) {
      for (let i = c[0] - r; i <= c[0] + r; i += 1) {
        if (i < 0 || i >= this.dims[0]) continue;
        for (let j = c[1] - r; j <= c[1] + r; j += 1) {
          if (j < 0 || j >= this.dims[1]) continue;
          for (let k = c[2] - r; k <= c[2] + r; k += 1) {
            if (k < 0 || k >= this.dims[2]) continue;
            // the shell of radius r only
            if (Math.max(Math.abs(i - c[0]), Math.abs(j - c[1]), Math.abs(k - c[2])) !== r) continue;
            const b = this.buckets.get(this.key([i, j, k]));
            if (!b) continue;
            for (const s of b) {
              const p = this.xyz;
              const d = (p[3 * s] - x) ** 2 + (p[3 * s + 1] - y) ** 2 + (p[3 * s + 2] - z) ** 2;
              if (d < bestD) {
                bestD = d;
                best = s;
              }
            }
          }
        }
      }
      // every point beyond shell r is at least r cells away
      if (best >= 0 && Math.sqrt(bestD) <= r * this.cell) break;
    }
    return best;
  }
}

export class View {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(BACKGROUND, 1);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 1000);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404858, 1.6));
    this.light = new THREE.DirectionalLight(0xffffff, 1.6);
    this.camera.add(this.light);
    this.light.position.set(1, 1, 2);
    this.scene.add(this.camera);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', () => this.render());
    this.groups = {
      mesh: new THREE.Group(),
      net: new THREE.Group(),
      iso: new THREE.Group(),
      boundaries: new THREE.Group(),
      wire: new THREE.Group(),
      marker: new THREE.Group(),
    };
    for (const g of Object.values(this.groups)) this.scene.add(g);
    this.groups.wire.visible = false;
    this.samples = null; // {points, colours}: each mesh vertex takes the colour of its nearest sample
    this.zebra = false;
    this.mode = 'surface'; // or 'model': meshes carry {field, body, face} and are coloured by main
    this.picked = null;
    this.onPick = null;
    this.raycaster = new THREE.Raycaster();
    const canvas = this.renderer.domElement;
    let down = null;
    canvas.addEventListener('pointerdown', (e) => {
      down = e.button === 0 ? [e.clientX, e.clientY] : null;
    });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || e.button !== 0) return;
      const moved = Math.hypot(e.clientX - down[0], e.clientY - down[1]);
      down = null;
      if (moved <= CLICK_SLOP && this.onPick) this.onPick(this.pick(e.clientX, e.clientY));
    });
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  static clear(group) {
    for (const child of [...group.children]) {
      group.remove(child);
      child.traverse((o) => {
        if (o.geometry) o.geometry.dispose();
        if (o.material) o.material.dispose();
      });
    }
  }

  /**
   * Which normals shade the meshes: "file" when every mesh has the GLB's own (the mesher's vertex normals, as
   * GLTFLoader reads NORMAL), "computed" when none has (three.js's from the triangles), else "mixed"; stated
   * on the container (data-mesh-normals).
   */
  noteNormals(fromFile, meshes) {
    this.container.dataset.meshNormals = fromFile === meshes ? 'file' : fromFile === 0 ? 'computed' : 'mixed';
  }

  /** Replace the shaded mesh by the GLB bytes; returns the triangle count. */
  async setMesh(arrayBuffer) {
    const gltf = await new GLTFLoader().parseAsync(arrayBuffer, '');
    View.clear(this.groups.mesh);
    this.mode = 'surface';
    this.picked = null;
    let triangles = 0;
    let meshes = 0;
    let fromFile = 0;
    gltf.scene.traverse((o) => {
      if (!o.isMesh) return;
      meshes += 1;
      if (o.geometry.getAttribute('normal')) fromFile += 1;
      const geometry = View.worldGeometry(o);
      triangles += View.triangles(geometry);
      this.groups.mesh.add(new THREE.Mesh(geometry, surfaceMaterial()));
    });
    this.noteNormals(fromFile, meshes);
    this.buildWire();
    this.setMarker(null);
    this.applyColours();
    return triangles;
  }

  /** The edges of every shaded mesh (each once), drawn when the wireframe is on; returns the edge count. */
  buildWire() {
    View.clear(this.groups.wire);
    let edges = 0;
    for (const mesh of this.groups.mesh.children) {
      const wire = new THREE.WireframeGeometry(mesh.geometry);
      edges += wire.getAttribute('position').count / 2;
      const lines = new THREE.LineSegments(wire, lineMaterial(WIRE, 0.00015));
      lines.userData.of = mesh;
      this.groups.wire.add(lines);
    }
    this.wireEdges = edges;
    this.container.dataset.wireEdges = String(edges);
    return edges;
  }

  setWireframe(on) {
    this.groups.wire.visible = on;
    this.render();
  }

  /** A marker at the picked point (or none). */
  setMarker(point) {
    View.clear(this.groups.marker);
    if (point) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(point, 3));
      const m = new THREE.PointsMaterial({ color: MARKER, size: 11, sizeAttenuation: false, depthTest: false });
      const pts = new THREE.Points(g, m);
      pts.renderOrder = 10;
      this.groups.marker.add(pts);
    }
    this.render();
  }

  static worldGeometry(o) {
    o.updateWorldMatrix(true, false);
    const geometry = o.geometry.clone().applyMatrix4(o.matrixWorld);
    if (!geometry.getAttribute('normal')) geometry.computeVertexNormals();
    return geometry;
  }

  static triangles(geometry) {
    return (geometry.index ? geometry.index.count : geometry.getAttribute('position').count) / 3;
  }

  /**
   * Replace the shaded mesh by a model's GLB files, each `{data, body}`: `body` null for the whole model's,
   * b for body b's alone (exported as a model of that one body: its body 0 is b). A mesh named
   * `model.bodies.<b>.faces.<f>` (itself or a node above it) is that face; one under a node `body.<b>` or
   * named as body b is that body's; with one body, every mesh is its. Each mesh keeps {field, body, face,
   * gltfRGB} in userData (face and body null when the file does not say). `bodyNames`: the model's body
   * names (`body.<b>` for a body without one). Returns {triangles, meshes, faceMeshes, bodyMeshes}.
   */
  async setModelMesh(files, bodyNames) {
    const parsed = await Promise.all(files.map((file) => new GLTFLoader().parseAsync(file.data, '')));
    View.clear(this.groups.mesh);
    this.mode = 'model';
    this.picked = null;
    this.samples = null;
    const unique = (name) => bodyNames.indexOf(name) === bodyNames.lastIndexOf(name);
    let triangles = 0;
    let faceMeshes = 0;
    let bodyMeshes = 0;
    let count = 0;
    let fromFile = 0;
    parsed.forEach((gltf, k) => {
      const only = files[k].body;
      const meshes = [];
      gltf.scene.traverse((o) => {
        if (o.isMesh) meshes.push(o);
      });
      for (const o of meshes) {
        const names = namesUp(o, gltf.parser);
        let body = null;
        let face = null;
        for (const name of names) {
          const m = FACE_FIELD.exec(name);
          if (m) {
            body = only !== null ? only : Number(m[1]);
            face = Number(m[2]);
            break;
          }
        }
        if (body === null && only !== null) body = only;
        if (body === null) {
          for (const name of names) {
            const m = BODY_NODE.exec(name);
            if (m) body = Number(m[1]);
            else if (bodyNames.includes(name) && unique(name)) body = bodyNames.indexOf(name);
            if (body !== null) break;
          }
        }
        if (body === null && bodyNames.length === 1) body = 0; // one body: every mesh is its own
        if (face !== null) faceMeshes += 1;
        if (body !== null) bodyMeshes += 1;
        if (o.geometry.getAttribute('normal')) fromFile += 1;
        const geometry = View.worldGeometry(o);
        triangles += View.triangles(geometry);
        const mesh = new THREE.Mesh(geometry, surfaceMaterial());
        const field = face !== null ? `model.bodies.${body}.faces.${face}` : body !== null ? `model.bodies.${body}` : 'model';
        mesh.userData = { body, face, field, gltfRGB: gltfRGB(o.material, gltf.parser) };
        this.groups.mesh.add(mesh);
        count += 1;
      }
    });
    this.noteNormals(fromFile, count);
    this.buildWire();
    this.setMarker(null);
    return { triangles, meshes: count, faceMeshes, bodyMeshes };
  }

  /** Colour each model mesh by `rgbOf(userData)` (RGB in [0, 1], sRGB as CAD files give them). */
  colourModel(rgbOf) {
    this.samples = null;
    this.setZebra(false);
    for (const mesh of this.groups.mesh.children) {
      const material = mesh.material;
      material.vertexColors = false;
      material.color.setRGB(...rgbOf(mesh.userData), THREE.SRGBColorSpace);
      if (material.emissive) material.emissive.set(mesh === this.picked ? PICKED : 0x000000);
      material.needsUpdate = true;
    }
    this.render();
  }

  /** The model mesh under a client (x, y) point and the hit point, or null. */
  pick(x, y) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((x - rect.left) / rect.width) * 2 - 1, -((y - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(ndc, this.camera);
    const visible = this.groups.mesh.children.filter((m) => m.visible);
    const hit = this.raycaster.intersectObjects(visible, false)[0];
    if (!hit) return null;
    // the mesh's own surface parameters, when the GLB carries them (TEXCOORD_0): interpolated by three
    const uv = hit.object.geometry.getAttribute('uv') && hit.uv ? [hit.uv.x, hit.uv.y] : null;
    return { mesh: hit.object, point: hit.point.toArray(), uv };
  }

  /** Highlight one mesh (or none). */
  highlight(mesh) {
    if (this.picked && this.picked.material && this.picked.material.emissive) this.picked.material.emissive.set(0x000000);
    this.picked = mesh;
    if (mesh && mesh.material.emissive) mesh.material.emissive.set(PICKED);
    this.render();
  }

  /** The diagonal of the shaded mesh's bounding box (0 when empty). */
  meshDiagonal() {
    const box = new THREE.Box3().setFromObject(this.groups.mesh);
    return box.isEmpty() ? 0 : box.getSize(new THREE.Vector3()).length();
  }

  /** Show or hide the meshes of body b (and their edges). */
  setBodyVisible(b, on) {
    for (const mesh of this.groups.mesh.children) if (mesh.userData.body === b) mesh.visible = on;
    for (const lines of this.groups.wire.children) lines.visible = lines.userData.of.visible;
    this.render();
  }

  /** Colour the mesh by samples: `points` [[x, y, z]..] or their flat coordinates (a Float64Array), and their
   * `colours` [[r, g, b]..] (0..1, sRGB); null for the plain surface colour. */
  setSamples(points, colours) {
    // colours are given in sRGB (as CSS and CAD files give them); vertex colours are linear
    const linear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
    this.samples = points && points.length
      ? { points, colours: colours.map((c) => c.map(linear)), nearest: new Nearest(points) }
      : null;
    this.applyColours();
  }

  /** Zebra stripes in place of the shading (on), or back to the colours (off). */
  setZebra(on) {
    this.zebra = on;
    for (const mesh of this.groups.mesh.children) {
      const wanted = on ? 'ShaderMaterial' : 'MeshStandardMaterial';
      if (mesh.material.type === wanted) continue;
      mesh.material.dispose();
      mesh.material = on ? zebraMaterial() : surfaceMaterial();
    }
    this.render();
  }

  /** Per-vertex colour of the nearest sample (a bucket grid: linear in the vertices). */
  applyColours() {
    for (const mesh of this.groups.mesh.children) {
      const material = mesh.material;
      if (material.type !== 'MeshStandardMaterial') continue;
      if (!this.samples) {
        if (this.mode === 'model') continue; // main colours the model's meshes (colourModel)
        material.vertexColors = false;
        material.color.set(SURFACE);
        material.needsUpdate = true;
        continue;
      }
      const { colours, nearest } = this.samples;
      const pos = mesh.geometry.getAttribute('position');
      const out = new Float32Array(pos.count * 3);
      for (let k = 0; k < pos.count; k += 1) {
        const s = nearest.query(pos.getX(k), pos.getY(k), pos.getZ(k));
        if (s >= 0) out.set(colours[s], 3 * k);
      }
      mesh.geometry.setAttribute('color', new THREE.BufferAttribute(out, 3));
      material.vertexColors = true;
      material.color.set(0xffffff);
      material.emissive.set(mesh === this.picked ? PICKED : 0x000000);
      material.needsUpdate = true;
    }
    this.render();
  }

  /** Control nets of B-spline patches: poles as points, rows and columns as a polygon. */
  setNets(patches) {
    View.clear(this.groups.net);
    const verts = [];
    const segs = [];
    for (const patch of patches) {
      const P = patch.poles;
      for (let i = 0; i < P.length; i += 1) {
        for (let j = 0; j < P[i].length; j += 1) {
          verts.push(...P[i][j]);
          if (i + 1 < P.length) segs.push(...P[i][j], ...P[i + 1][j]);
          if (j + 1 < P[i].length) segs.push(...P[i][j], ...P[i][j + 1]);
        }
      }
    }
    const pts = new THREE.BufferGeometry();
    pts.setAttribute('position', new THREE.Float32BufferAttribute(verts, 3));
    this.groups.net.add(new THREE.Points(pts, new THREE.PointsMaterial({ color: NET, size: 7, sizeAttenuation: false })));
    const lines = new THREE.BufferGeometry();
    lines.setAttribute('position', new THREE.Float32BufferAttribute(segs, 3));
    this.groups.net.add(new THREE.LineSegments(lines, lineMaterial(NET, 0.0002)));
    this.render();
  }

  /** Polylines (arrays of [x, y, z]) into a group, as line segments of one colour. */
  setPolylines(name, polylines) {
    const group = this.groups[name];
    View.clear(group);
    const segs = [];
    for (const line of polylines) {
      for (let k = 0; k + 1 < line.length; k += 1) segs.push(...line[k], ...line[k + 1]);
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(segs, 3));
    const material = name === 'boundaries' ? lineMaterial(BOUNDARY, 0.0006) : lineMaterial(ISO, 0.0003);
    group.add(new THREE.LineSegments(geometry, material));
    this.render();
  }

  setVisible(name, on) {
    this.groups[name].visible = on;
    this.render();
  }

  /**
   * The direction the camera looks from: oblique to the surface's mean normal (area-weighted; 40 degrees off it,
   * toward the world's up and a fixed side) so that an open surface is never seen edge-on; closed shapes
   * (no mean normal) from the fixed oblique direction.
   */
  viewDirection() {
    const fixed = new THREE.Vector3(1.0, -1.6, 1.1).normalize();
    const sum = new THREE.Vector3();
    let area = 0;
    const a = new THREE.Vector3();
    const b = new THREE.Vector3();
    const c = new THREE.Vector3();
    const n = new THREE.Vector3();
    for (const mesh of this.groups.mesh.children) {
      if (!mesh.visible) continue;
      const pos = mesh.geometry.getAttribute('position');
      const index = mesh.geometry.index;
      const count = index ? index.count : pos.count;
      const step = Math.max(1, Math.floor(count / 3 / 20000)) * 3; // at most ~20k triangles looked at
      for (let t = 0; t + 2 < count; t += step) {
        const [i, j, k] = index ? [index.getX(t), index.getX(t + 1), index.getX(t + 2)] : [t, t + 1, t + 2];
        a.fromBufferAttribute(pos, i);
        b.fromBufferAttribute(pos, j).sub(a);
        c.fromBufferAttribute(pos, k).sub(a);
        n.crossVectors(b, c);
        area += n.length();
        sum.add(n);
      }
    }
    if (!(area > 0) || sum.length() < 0.3 * area) {
      this.container.dataset.viewAngle = 'closed';
      return fixed;
    }
    const normal = sum.normalize();
    // the side the normal faces: the one a viewer of the fixed direction would see it from
    if (normal.dot(fixed) < 0) normal.negate();
    let side = fixed.clone().addScaledVector(normal, -fixed.dot(normal));
    if (side.length() < 1e-6) side = new THREE.Vector3(1, 0, 0).addScaledVector(normal, -normal.x);
    side.normalize();
    const tilt = THREE.MathUtils.degToRad(40);
    const dir = normal.clone().multiplyScalar(Math.cos(tilt)).addScaledVector(side, Math.sin(tilt)).normalize();
    // the angle between the line of sight and the mean normal, and the normal (for tests and the curious)
    this.container.dataset.viewAngle = String(THREE.MathUtils.radToDeg(Math.acos(Math.min(1, dir.dot(normal)))));
    this.container.dataset.meanNormal = normal.toArray().join(',');
    return dir;
  }

  /** Frame the shaded surface (the control net may reach beyond it), or with `withNet` the net as well. */
  fit(withNet = false) {
    const box = new THREE.Box3().setFromObject(this.groups.mesh);
    if (box.isEmpty() || withNet) box.union(new THREE.Box3().setFromObject(this.groups.net));
    if (box.isEmpty()) return;
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 1e-9);
    const dir = this.viewDirection();
    // the distance at which every vertex fits the view both ways (tighter than the bounding sphere for long,
    // thin surfaces), never nearer than the sphere's radius
    this.camera.position.copy(sphere.center).addScaledVector(dir, r);
    this.camera.lookAt(sphere.center);
    this.camera.updateMatrixWorld();
    const tanV = Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2));
    const tanH = tanV * this.camera.aspect;
    const right = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 0);
    const up = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 1);
    let dist = r * 0.5;
    const corner = new THREE.Vector3();
    const reach = (p) => {
      p.sub(sphere.center);
      const toward = p.dot(dir); // nearer the camera: needs more distance
      dist = Math.max(dist, Math.abs(p.dot(right)) / tanH + toward, Math.abs(p.dot(up)) / tanV + toward);
    };
    const groups = withNet ? [this.groups.mesh, this.groups.net] : [this.groups.mesh];
    let seen = 0;
    for (const group of groups) {
      group.traverse((o) => {
        const pos = o.geometry && o.geometry.getAttribute('position');
        if (!pos || !o.visible) return;
        const step = Math.max(1, Math.floor(pos.count / 50000));
        for (let k = 0; k < pos.count; k += step) reach(corner.fromBufferAttribute(pos, k).applyMatrix4(o.matrixWorld));
        seen += pos.count;
      });
    }
    if (!seen) {
      for (let k = 0; k < 8; k += 1) {
        reach(corner.set(k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y, k & 4 ? box.max.z : box.min.z));
      }
    }
    dist = Math.max(dist * 1.08, r * 1.05);
    this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
    this.camera.near = dist / 100;
    this.camera.far = dist * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(sphere.center);
    this.controls.update();
    this.render();
  }
}
