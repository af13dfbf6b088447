// The 3D views: one acetabular surface (per-face pressure colours, unlit, so a pixel's
// colour is the colour bar's; region borders and names, the peak marker, the head as a
// wireframe), and the femoral head's own map (HeadView).
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { colourOf, differenceColourOf } from "./colours.js";
import { label } from "./labels.js";

// What every 3D view shares: an unlit WebGL canvas whose pixels are the colour bar's
// bytes, a white scene, a camera for a joint of this radius, orbit controls, resizing,
// and reading back what was drawn.
class View {
  constructor(container, radius) {
    this.container = container;
    this.radius = radius;
    this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);
    // The colours are the colour bar's bytes: no colour management on the way out.
    this.renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    container.appendChild(this.renderer.domElement);
    this.canvas = this.renderer.domElement;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xffffff);
    this.camera = new THREE.PerspectiveCamera(35, 1, radius * 0.1, radius * 40);
  }

  // Once the scene is built and the camera aimed: the controls, and the first drawing.
  start() {
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.addEventListener("change", () => this.render());
    new ResizeObserver(() => this.resize()).observe(this.container);
    this.resize();
  }

  resize() {
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, false);
    this.canvas.style.width = `${width}px`;
    this.canvas.style.height = `${height}px`;
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  // The framebuffer's colour at (x, y) CSS pixels of the canvas (what was drawn there,
  // whatever HTML lies above it).
  pixelAt(x, y) {
    const gl = this.renderer.getContext();
    const out = new Uint8Array(4);
    gl.readPixels(Math.round(x), this.canvas.height - 1 - Math.round(y), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
    return Array.from(out.slice(0, 3));
  }

  _toScreen(point) {
    const p = point.clone().project(this.camera);
    return { x: ((p.x + 1) / 2) * this.container.clientWidth, y: ((1 - p.y) / 2) * this.container.clientHeight };
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}

// Line segments on the edges shared by two faces of different labels, each end scaled
// by ``scale`` from the centre (a little toward the viewer), in one colour.
function borders(v, faces, labels, scale, colour) {
  const owner = new Map();
  const points = [];
  for (let e = 0; e < faces.length / 3; e += 1) {
    for (let c = 0; c < 3; c += 1) {
      const a = faces[3 * e + c];
      const b = faces[3 * e + ((c + 1) % 3)];
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      const other = owner.get(key);
      if (other === undefined) owner.set(key, e);
      else if (labels[other] !== labels[e]) {
        for (const p of [a, b]) points.push(v[3 * p] * scale, v[3 * p + 1] * scale, v[3 * p + 2] * scale);
      }
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute("position", new THREE.Float32BufferAttribute(points, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: colour }));
}

export class SurfaceView extends View {
  // mode "pressure" (the colour bar's turbo, 0 to vmax) or "difference" (a signed
  // scale, -vmax to vmax).
  constructor(container, frames, mode = "pressure") {
    const { header, arrays } = frames;
    super(container, header.geometry.head_radius_mm);
    this.mode = mode;
    this.header = header;
    this.arrays = arrays;
    this.faces = arrays.faces;
    this.elements = this.faces.length / 3;
    this.frame = 0;
    this.vmax = header.pressure_max_mpa || 1e-12;
    this._surface();
    // Edges shared by faces of two regions, drawn a little toward the centre (toward the viewer).
    this.scene.add(borders(arrays.vertices_mm, this.faces, arrays.regions, 0.995, 0xffffff));
    this._head();
    this._marker();
    this._labels();
    this._aim();
    this.start();
  }

  _surface() {
    const v = this.arrays.vertices_mm;
    const positions = new Float32Array(this.elements * 9);
    for (let e = 0; e < this.elements; e += 1) {
      for (let c = 0; c < 3; c += 1) {
        const p = this.faces[3 * e + c];
        positions.set([v[3 * p], v[3 * p + 1], v[3 * p + 2]], 9 * e + 3 * c);
      }
    }
    this.colours = new Uint8Array(this.elements * 9);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
    this.colourAttribute = new THREE.BufferAttribute(this.colours, 3, true);
    geometry.setAttribute("color", this.colourAttribute);
    const material = new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.scene.add(new THREE.Mesh(geometry, material));
  }

  _head() {
    const sphere = new THREE.WireframeGeometry(new THREE.SphereGeometry(this.radius * 0.98, 18, 12));
    this.head = new THREE.LineSegments(sphere, new THREE.LineBasicMaterial({ color: 0xd2d2d2 }));
    this.head.visible = false; // off by default: the surface alone; a toggle shows it
    this.scene.add(this.head);
  }

  _marker() {
    const ring = new THREE.RingGeometry(this.radius * 0.07, this.radius * 0.1, 32);
    this.marker = new THREE.Mesh(ring, new THREE.MeshBasicMaterial({ color: 0x000000, side: THREE.DoubleSide }));
    this.scene.add(this.marker);
  }

  _labels() {
    const names = this.header.region_names;
    const sums = names.map(() => [0, 0, 0]);
    const v = this.arrays.vertices_mm;
    for (let e = 0; e < this.elements; e += 1) {
      const s = sums[this.arrays.regions[e]];
      for (let c = 0; c < 3; c += 1) {
        const p = this.faces[3 * e + c];
        s[0] += v[3 * p];
        s[1] += v[3 * p + 1];
        s[2] += v[3 * p + 2];
      }
    }
    this.labels = names.map((name, k) => {
      const direction = new THREE.Vector3(...sums[k]);
      const div = document.createElement("div");
      div.className = "region-label";
      div.textContent = label(name);
      this.container.appendChild(div);
      return { div, point: direction.lengthSq() > 0 ? direction.normalize().multiplyScalar(this.radius) : null };
    });
  }

  _aim() {
    // From the socket's opening, looking into it along its pole, superior up.
    const pole = new THREE.Vector3(...this.header.geometry.pole);
    this.camera.position.copy(pole.clone().multiplyScalar(-this.radius * 4.2));
    const up = new THREE.Vector3(0, 1, 0).addScaledVector(pole, -pole.y);
    this.camera.up.copy(up.lengthSq() > 1e-9 ? up.normalize() : new THREE.Vector3(1, 0, 0));
    this.camera.lookAt(0, 0, 0);
  }

  showHead(visible) {
    this.head.visible = visible;
    this.render();
  }

  setScale(vmax) {
    this.vmax = vmax;
    this.setFrame(this.frame);
  }

  setFrame(k) {
    this.frame = k;
    const pressure = this.arrays.pressure_mpa.subarray(k * this.elements, (k + 1) * this.elements);
    for (let e = 0; e < this.elements; e += 1) {
      const [r, g, b] =
        this.mode === "difference" ? differenceColourOf(pressure[e], this.vmax) : colourOf(pressure[e], this.vmax);
      for (let c = 0; c < 3; c += 1) this.colours.set([r, g, b], 9 * e + 3 * c);
    }
    this.colourAttribute.needsUpdate = true;
    const peak = this.header.peak_location_mm[k];
    this.marker.visible = Boolean(peak);
    if (peak) {
      const at = new THREE.Vector3(...peak).multiplyScalar(0.99);
      this.marker.position.copy(at);
      this.marker.lookAt(0, 0, 0);
    }
    this.render();
  }

  peakOnScreen() {
    const peak = this.header.peak_location_mm[this.frame];
    return peak ? this._toScreen(new THREE.Vector3(...peak)) : null;
  }

  render() {
    super.render();
    for (const { div, point } of this.labels) {
      if (!point) continue;
      const at = this._toScreen(point);
      div.style.left = `${at.x}px`;
      div.style.top = `${at.y}px`;
    }
  }
}

// The femoral head's map (the result's femoral_head): its peak over the cases as face
// colours on the head (femur frame at neutral), seen from above, anterior up, with a
// lesion's faces outlined in black.
export class HeadView extends View {
  constructor(container, frames, vmax) {
    const { arrays } = frames;
    const v = arrays.head_vertices_mm;
    super(container, Math.hypot(v[0], v[1], v[2]));
    const faces = arrays.head_faces;
    const peak = arrays.head_peak_pressure_mpa;
    const count = faces.length / 3;
    this.vmax = vmax;
    const positions = new Float32Array(count * 9);
    const colours = new Uint8Array(count * 9);
    for (let f = 0; f < count; f += 1) {
      const rgb = colourOf(peak[f], vmax);
      for (let c = 0; c < 3; c += 1) {
        const p = faces[3 * f + c];
        positions.set([v[3 * p], v[3 * p + 1], v[3 * p + 2]], 9 * f + 3 * c);
        colours.set(rgb, 9 * f + 3 * c);
      }
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute("color", new THREE.BufferAttribute(colours, 3, true));
    this.scene.add(new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ vertexColors: true })));
    // The lesion's outline: edges between its faces and intact ones, a little outside the head.
    if (arrays.head_lesion) this.scene.add(borders(v, faces, arrays.head_lesion, 1.004, 0x000000));
    let top = 0; // the face of the largest peak, where the colour bar's top colour is
    for (let f = 1; f < count; f += 1) if (peak[f] > peak[top]) top = f;
    this.peakPoint = new THREE.Vector3();
    for (let c = 0; c < 3; c += 1) {
      const p = faces[3 * top + c];
      this.peakPoint.add(new THREE.Vector3(v[3 * p], v[3 * p + 1], v[3 * p + 2]).multiplyScalar(1 / 3));
    }
    this.camera.position.set(0, this.radius * 4.2, 0);
    this.camera.up.set(1, 0, 0); // anterior up
    this.camera.lookAt(0, 0, 0);
    this.start();
  }

  peakOnScreen() {
    return this._toScreen(this.peakPoint);
  }
}
