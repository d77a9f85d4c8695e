// The 3-D view: the shaded GLB mesh (optionally coloured by deviation), the control net, the
// isoparametric lines and the patch boundaries, in the model's own (Z-up) coordinates; a model's
// meshes per body and face, with picking.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { colourAt, position } from './colormap.js';
import { BODY_NODE, FACE_FIELD } from './model.js';

export const BACKGROUND = 0x20242c;
const SURFACE = 0xb8c4d6;
const NET = 0xff8a3d;
const ISO = 0x1b2a4a;
const BOUNDARY = 0xe8414f;
const PICKED = 0x4a3a00; // the emissive glow of the picked face (or body)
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
    };
    for (const g of Object.values(this.groups)) this.scene.add(g);
    this.samples = null;
    this.colourByDeviation = true;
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

  /** Replace the shaded mesh by the GLB bytes; returns the triangle count. */
  async setMesh(arrayBuffer) {
    const gltf = await new GLTFLoader().parseAsync(arrayBuffer, '');
    View.clear(this.groups.mesh);
    this.mode = 'surface';
    this.picked = null;
    let triangles = 0;
    gltf.scene.traverse((o) => {
      if (!o.isMesh) return;
      const geometry = View.worldGeometry(o);
      triangles += View.triangles(geometry);
      this.groups.mesh.add(new THREE.Mesh(geometry, surfaceMaterial()));
    });
    this.applyColours();
    return triangles;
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
        const geometry = View.worldGeometry(o);
        triangles += View.triangles(geometry);
        const mesh = new THREE.Mesh(geometry, surfaceMaterial());
        const field = face !== null ? `model.bodies.${body}.faces.${face}` : body !== null ? `model.bodies.${body}` : 'model';
        mesh.userData = { body, face, field, gltfRGB: gltfRGB(o.material, gltf.parser) };
        this.groups.mesh.add(mesh);
        count += 1;
      }
    });
    return { triangles, meshes: count, faceMeshes, bodyMeshes };
  }

  /** Colour each model mesh by `rgbOf(userData)` (RGB in [0, 1], sRGB as CAD files give them). */
  colourModel(rgbOf) {
    for (const mesh of this.groups.mesh.children) {
      const material = mesh.material;
      material.vertexColors = false;
      material.color.setRGB(...rgbOf(mesh.userData), THREE.SRGBColorSpace);
      material.emissive.set(mesh === this.picked ? PICKED : 0x000000);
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
    return hit ? { mesh: hit.object, point: hit.point.toArray() } : null;
  }

  /** Highlight one mesh (or none). */
  highlight(mesh) {
    if (this.picked && this.picked.material) this.picked.material.emissive.set(0x000000);
    this.picked = mesh;
    if (mesh) mesh.material.emissive.set(PICKED);
    this.render();
  }

  /** The diagonal of the shaded mesh's bounding box (0 when empty). */
  meshDiagonal() {
    const box = new THREE.Box3().setFromObject(this.groups.mesh);
    return box.isEmpty() ? 0 : box.getSize(new THREE.Vector3()).length();
  }

  /** Show or hide the meshes of body b. */
  setBodyVisible(b, on) {
    for (const mesh of this.groups.mesh.children) if (mesh.userData.body === b) mesh.visible = on;
    this.render();
  }

  /** The cross-check's samples {points, deviation} and their log scale, used to colour the mesh. */
  setDeviation(points, deviation, scale) {
    this.samples = { points, deviation, scale };
    this.applyColours();
  }

  setColourByDeviation(on) {
    this.colourByDeviation = on;
    this.applyColours();
  }

  /** Per-vertex colour of the nearest deviation sample (brute force: meshes and maps are small). */
  applyColours() {
    if (this.mode === 'model') return;
    for (const mesh of this.groups.mesh.children) {
      const material = mesh.material;
      if (!this.colourByDeviation || !this.samples) {
        material.vertexColors = false;
        material.color.set(SURFACE);
        material.needsUpdate = true;
        continue;
      }
      const { points, deviation, scale } = this.samples;
      const pos = mesh.geometry.getAttribute('position');
      const colours = new Float32Array(pos.count * 3);
      const sampleColours = deviation.map((d) => colourAt(position(scale, d)));
      for (let k = 0; k < pos.count; k += 1) {
        const x = pos.getX(k);
        const y = pos.getY(k);
        const z = pos.getZ(k);
        let best = 0;
        let bestD = Infinity;
        for (let s = 0; s < points.length; s += 1) {
          const p = points[s];
          const d = (p[0] - x) ** 2 + (p[1] - y) ** 2 + (p[2] - z) ** 2;
          if (d < bestD) {
            bestD = d;
            best = s;
          }
        }
        colours.set(sampleColours[best], 3 * k);
      }
      mesh.geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
      material.vertexColors = true;
      material.color.set(0xffffff);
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

  /** Frame the shaded surface (the control net may reach beyond it), or with `withNet` the net as well. */
  fit(withNet = false) {
    const box = new THREE.Box3().setFromObject(this.groups.mesh);
    if (box.isEmpty() || withNet) box.union(new THREE.Box3().setFromObject(this.groups.net));
    if (box.isEmpty()) return;
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 1e-9);
    const half = Math.atan(Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2)) * Math.min(1, this.camera.aspect));
    const dist = (r / Math.sin(half)) * 1.05;
    const dir = new THREE.Vector3(1.0, -1.6, 1.1).normalize();
    this.camera.position.copy(sphere.center).addScaledVector(dir, dist);
    this.camera.near = dist / 100;
    this.camera.far = dist * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(sphere.center);
    this.controls.update();
    this.render();
  }
}
