// The Three.js skeleton view: bones as cylinders from each joint's origin to its tip, joints as
// spheres, a ground grid, orbit/pan/zoom, and an optional camera that follows the root.
//
// Positions arrive in file units (BVH: whatever the exporter used, often cm or inches; ASF/AMC:
// the ASF's `length` unit). The view rescales so the skeleton is 1.7 scene units (metres) tall,
// measured on the first frame, which keeps the grid, camera and bone thickness sensible for any
// file. Both formats are Y-up by convention; a file whose first pose is much taller along Z than
// along Y is taken to be Z-up and turned upright.
// The view renders on demand (a change of frame, colour, size or camera), not continuously.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { LoadedMotion } from '../core/types';

const HUMAN_HEIGHT = 1.7; // scene units the first pose is scaled to
const BONE_RADIUS = 0.022;
const JOINT_RADIUS = 0.032;

export class SkeletonViewer {
  readonly available: boolean;
  private renderer: THREE.WebGLRenderer | null = null;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(40, 1, 0.01, 500);
  private controls: OrbitControls | null = null;
  private bones: THREE.InstancedMesh | null = null;
  private joints: THREE.InstancedMesh | null = null;
  private boneMaterial = new THREE.MeshStandardMaterial({ color: 0x4aa3ff, roughness: 0.55, metalness: 0.05 });
  private jointMaterial = new THREE.MeshStandardMaterial({ color: 0xe8eef3, roughness: 0.4 });
  private grid: THREE.GridHelper;
  private motion: LoadedMotion | null = null;
  private scale = 1;
  private zUp = false;
  private floor = 0;
  private frame = 0;
  private follow = false;
  private lastRoot = new THREE.Vector3();
  private renderQueued = false;
  private resizeObserver: ResizeObserver;

  constructor(private container: HTMLElement) {
    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: true, alpha: true, preserveDrawingBuffer: true });
    } catch {
      this.renderer = null;
    }
    this.available = this.renderer !== null;
    this.grid = new THREE.GridHelper(20, 40, 0x4a6275, 0x24323f);
    this.scene.add(this.grid);
    this.scene.add(new THREE.HemisphereLight(0xdfe9f3, 0x202830, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 6, 4);
    this.scene.add(sun);
    this.camera.position.set(3, 1.8, 4);

    if (this.renderer) {
      this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
      container.prepend(this.renderer.domElement);
      this.renderer.domElement.setAttribute('aria-label', 'Skeleton: drag to orbit, right-drag or Shift-drag to pan, wheel to zoom');
      this.renderer.domElement.setAttribute('role', 'img');
      this.controls = new OrbitControls(this.camera, this.renderer.domElement);
      this.controls.enableDamping = false;
      this.controls.addEventListener('change', () => this.requestRender());
    }
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
  }

  /** Shows a new motion at frame 0 and frames the camera on it. */
  setMotion(motion: LoadedMotion | null): void {
    this.motion = motion;
    for (const mesh of [this.bones, this.joints]) {
      if (mesh) {
        this.scene.remove(mesh);
        mesh.geometry.dispose();
        mesh.dispose();
      }
    }
    this.bones = this.joints = null;
    if (!motion) {
      this.requestRender();
      return;
    }
    const n = motion.info.joints.length;
    this.measure(motion);
    // Unit cylinder spanning y in [0, 1], so an instance matrix maps it from origin to tip.
    const boneGeometry = new THREE.CylinderGeometry(1, 1, 1, 10, 1).translate(0, 0.5, 0);
    this.bones = new THREE.InstancedMesh(boneGeometry, this.boneMaterial, n);
    this.joints = new THREE.InstancedMesh(new THREE.SphereGeometry(1, 14, 10), this.jointMaterial, n);
    this.bones.frustumCulled = this.joints.frustumCulled = false; // bounds change every frame
    this.scene.add(this.bones, this.joints);
    this.frame = -1;
    this.setFrame(0);
    this.resetCamera();
  }

  setFrame(frame: number): void {
    const motion = this.motion;
    if (!motion || !this.bones || !this.joints) return;
    const f = Math.min(Math.max(0, Math.floor(frame)), motion.info.frames - 1);
    if (f === this.frame) return;
    this.frame = f;
    const n = motion.info.joints.length;
    const o = new THREE.Vector3();
    const t = new THREE.Vector3();
    const dir = new THREE.Vector3();
    const up = new THREE.Vector3(0, 1, 0);
    const q = new THREE.Quaternion();
    const m = new THREE.Matrix4();
    const s = new THREE.Vector3();
    for (let j = 0; j < n; j++) {
      this.point(motion.frames.origins, f, j, o);
      this.point(motion.frames.tips, f, j, t);
      m.compose(o, q.identity(), s.setScalar(JOINT_RADIUS));
      this.joints.setMatrixAt(j, m);
      dir.subVectors(t, o);
      const length = dir.length();
      if (length < 1e-6) {
        m.makeScale(0, 0, 0);
      } else {
        q.setFromUnitVectors(up, dir.divideScalar(length));
        m.compose(o, q, s.set(BONE_RADIUS, length, BONE_RADIUS));
      }
      this.bones.setMatrixAt(j, m);
    }
    this.bones.instanceMatrix.needsUpdate = true;
    this.joints.instanceMatrix.needsUpdate = true;
    if (this.follow && this.controls) {
      this.point(motion.frames.origins, f, 0, o);
      o.y = this.lastRoot.y; // follow across the floor, not up and down with every step
      const delta = o.clone().sub(this.lastRoot);
      this.camera.position.add(delta);
      this.controls.target.add(delta);
      this.lastRoot.copy(o);
      this.controls.update();
    }
    this.requestRender();
  }

  /** Bone colour: the colour of the current segment's cluster. */
  setBoneColour(css: string): void {
    const c = new THREE.Color(css);
    if (!c.equals(this.boneMaterial.color)) {
      this.boneMaterial.color.copy(c);
      this.requestRender();
    }
  }

  setFollowRoot(on: boolean): void {
    this.follow = on;
    if (on && this.motion) {
      this.point(this.motion.frames.origins, Math.max(0, this.frame), 0, this.lastRoot);
      this.lastRoot.y = this.controls?.target.y ?? this.lastRoot.y;
    }
  }

  resetCamera(): void {
    if (!this.motion || !this.controls) return;
    const root = new THREE.Vector3();
    this.point(this.motion.frames.origins, Math.max(0, this.frame), 0, root);
    const target = new THREE.Vector3(root.x, this.floor + HUMAN_HEIGHT * 0.5, root.z);
    this.controls.target.copy(target);
    this.camera.position.set(target.x + 2.0, target.y + 0.7, target.z + 2.8);
    this.lastRoot.set(root.x, target.y, root.z);
    this.controls.update();
    this.requestRender();
  }

  /** PNG of the current view, or null without WebGL. */
  snapshot(): string | null {
    if (!this.renderer) return null;
    this.renderer.render(this.scene, this.camera);
    return this.renderer.domElement.toDataURL('image/png');
  }

  dispose(): void {
    this.resizeObserver.disconnect();
    this.controls?.dispose();
    this.renderer?.dispose();
  }

  /** Scene position of joint j at frame f from a flattened [frame][joint][xyz] array. */
  private point(array: Float32Array, f: number, j: number, out: THREE.Vector3): THREE.Vector3 {
    const n = this.motion!.info.joints.length;
    const i = (f * n + j) * 3;
    const x = array[i];
    const y = array[i + 1];
    const z = array[i + 2];
    // Z-up to Y-up is a -90 degree turn about X: (x, y, z) -> (x, z, -y).
    if (this.zUp) out.set(x, z, -y);
    else out.set(x, y, z);
    return out.multiplyScalar(this.scale);
  }

  /** Unit scale and up axis from the first pose; the floor from the lowest point of the motion. */
  private measure(motion: LoadedMotion): void {
    const n = motion.info.joints.length;
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (const array of [motion.frames.origins, motion.frames.tips]) {
      for (let j = 0; j < n; j++) {
        for (let a = 0; a < 3; a++) {
          const v = array[j * 3 + a];
          if (Number.isFinite(v)) {
            min[a] = Math.min(min[a], v);
            max[a] = Math.max(max[a], v);
          }
        }
      }
    }
    const extentY = max[1] - min[1];
    const extentZ = max[2] - min[2];
    this.zUp = extentZ > 1.5 * extentY;
    const height = this.zUp ? extentZ : extentY;
    this.scale = height > 1e-9 && Number.isFinite(height) ? HUMAN_HEIGHT / height : 1;
    // The floor is the lowest point over the whole take, sampled (a jump must not sink the grid).
    let floor = Infinity;
    const stride = Math.max(1, Math.floor(motion.info.frames / 400));
    const p = new THREE.Vector3();
    for (let f = 0; f < motion.info.frames; f += stride) {
      for (let j = 0; j < n; j++) {
        floor = Math.min(floor, this.point(motion.frames.tips, f, j, p).y, this.point(motion.frames.origins, f, j, p).y);
      }
    }
    this.floor = Number.isFinite(floor) ? floor : 0;
    this.grid.position.y = this.floor - JOINT_RADIUS;
    // Centre the grid under the take's first root position so long walks stay on it.
    this.point(motion.frames.origins, 0, 0, p);
    this.grid.position.x = Math.round(p.x);
    this.grid.position.z = Math.round(p.z);
  }

  private resize(): void {
    if (!this.renderer) return;
    const width = Math.max(1, this.container.clientWidth);
    const height = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(width, height, true);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  private requestRender(): void {
    if (this.renderQueued || !this.renderer) return;
    this.renderQueued = true;
    requestAnimationFrame(() => {
      this.renderQueued = false;
      this.renderer!.render(this.scene, this.camera);
    });
  }
}
