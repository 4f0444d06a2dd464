// The Three.js skeleton view: bones as cylinders from each joint's origin to its tip, joints as
// spheres, a ground grid, orbit/pan/zoom, and an optional camera that follows the root.
// On load (and Reset view) the camera frames the whole take: every pose it passes through, seen
// side-on to the path it travels. Follow root glides to a close view of the performer and keeps
// them centred, the camera easing after the root (so a scrub or a step does not jolt it).
//
// Positions arrive in file units (BVH: whatever the exporter used, often cm or inches; ASF/AMC:
// the ASF's `length` unit). The view rescales so the skeleton is 1.7 scene units (metres) tall,
// measured on the first frame, which keeps the grid, camera and bone thickness sensible for any
// file. Both formats are Y-up by convention; a file whose first pose is much taller along Z than
// along Y is taken to be Z-up and turned upright.
// The view renders on demand (a change of frame, colour, size or camera), not continuously.
// Camera presets look at the performer from the front, the side or the top, as they face at the
// frame shown (from the hips, else the shoulders); the root's path is drawn on the floor, with a
// ring where the root is now.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import type { LoadedMotion } from '../core/types';

const HUMAN_HEIGHT = 1.7; // scene units the first pose is scaled to
const BONE_RADIUS = 0.022;
const JOINT_RADIUS = 0.032;
const FOLLOW_DISTANCE = 3.6; // scene units from the performer while following
const FOLLOW_EASE_SECONDS = 0.25; // time constant of the camera catching up with the root
const FRAME_MARGIN = 0.85; // share of the view the framed take may fill
const PATH_COLOUR = 0xffd166;
const PATH_POINTS = 5000; // the root's path drawn through at most this many frames

export type CameraPreset = 'front' | 'side' | 'top';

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
  private followTarget = new THREE.Vector3(); // where the camera's target eases to
  private followOffset: THREE.Vector3 | null = null; // camera - target to glide to, once
  private followAnimating = false;
  private takeBox = new THREE.Box3(); // every sampled pose of the take, in scene units
  private takeAxis = new THREE.Vector3(1, 0, 0); // the path's main horizontal direction
  private renderQueued = false;
  private resizeObserver: ResizeObserver;
  private path: THREE.Line | null = null;
  private pathMarker: THREE.Mesh;
  private showPath = true;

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
    this.pathMarker = new THREE.Mesh(
      new THREE.RingGeometry(0.07, 0.1, 24).rotateX(-Math.PI / 2),
      new THREE.MeshBasicMaterial({ color: PATH_COLOUR, transparent: true, opacity: 0.9, side: THREE.DoubleSide }),
    );
    this.pathMarker.visible = false;
    this.scene.add(this.pathMarker);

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
    if (this.path) {
      this.scene.remove(this.path);
      this.path.geometry.dispose();
      (this.path.material as THREE.Material).dispose();
      this.path = null;
    }
    this.pathMarker.visible = false;
    if (!motion) {
      this.requestRender();
      return;
    }
    const n = motion.info.joints.length;
    this.measure(motion);
    this.makePath();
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
    this.point(motion.frames.origins, f, 0, o);
    if (Number.isFinite(o.x + o.z)) this.pathMarker.position.set(o.x, this.floor + 0.004, o.z);
    this.pathMarker.visible = this.showPath && Number.isFinite(o.x + o.z);
    if (this.follow) this.followRootAt(f);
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
    if (on && this.motion && this.controls) {
      // Glide in to a close view from where the camera looks now.
      const offset = this.camera.position.clone().sub(this.controls.target);
      offset.y = Math.max(offset.y, 0.2 * offset.length());
      this.followOffset = offset.setLength(FOLLOW_DISTANCE);
      this.followRootAt(Math.max(0, this.frame));
    } else {
      this.followOffset = null;
    }
  }

  /** Shows or hides the root's path on the floor. */
  setShowPath(on: boolean): void {
    this.showPath = on;
    if (this.path) this.path.visible = on;
    this.pathMarker.visible = on && this.motion !== null;
    this.container.dataset.path = on ? 'on' : 'off';
    this.requestRender();
  }

  /**
   * Looks at the performer from the front, the side (their right) or the top (their front up on
   * the screen), as they face at the frame shown: the whole take framed that way, or, following
   * the root, gliding to the performer from there.
   */
  setView(preset: CameraPreset): void {
    if (!this.motion || !this.controls) return;
    const f = Math.max(0, this.frame);
    const forward = this.facing(f);
    const up = new THREE.Vector3(0, 1, 0);
    const back =
      preset === 'front'
        ? forward.clone()
        : preset === 'side'
          ? new THREE.Vector3().crossVectors(forward, up).normalize()
          : up.clone().addScaledVector(forward, -0.02).normalize(); // a hair behind, so the front is up
    if (preset !== 'top') back.multiplyScalar(Math.cos(THREE.MathUtils.degToRad(8))).setY(Math.sin(THREE.MathUtils.degToRad(8)));
    this.container.dataset.view = preset;
    if (this.follow) {
      this.followOffset = back.multiplyScalar(FOLLOW_DISTANCE);
      this.followRootAt(f);
      return;
    }
    this.frameTake(back);
    this.controls.update();
    this.requestRender();
  }

  /** Frames the whole take (or, following the root, the performer at once). */
  resetCamera(): void {
    if (!this.motion || !this.controls) return;
    delete this.container.dataset.view;
    if (this.follow) {
      this.rootTarget(Math.max(0, this.frame), this.controls.target);
      this.camera.position.copy(this.controls.target).add(this.viewDirection().multiplyScalar(FOLLOW_DISTANCE));
      this.followTarget.copy(this.controls.target);
      this.followOffset = null;
    } else {
      this.frameTake();
    }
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

  /** The direction from the target to the camera: side-on to the path, from above and ahead. */
  private viewDirection(): THREE.Vector3 {
    // Across the path's main direction, turned 35 degrees along it, both on the side of the
    // default three-quarter view (+x, +z); 15 degrees above the horizon.
    const towardsDefault = (v: THREE.Vector3) => (v.x * 2 + v.z * 2.8 < 0 ? v.negate() : v);
    const across = towardsDefault(new THREE.Vector3(-this.takeAxis.z, 0, this.takeAxis.x));
    const along = towardsDefault(this.takeAxis.clone());
    const turn = THREE.MathUtils.degToRad(35);
    const rise = THREE.MathUtils.degToRad(15);
    const horizontal = across.multiplyScalar(Math.cos(turn)).addScaledVector(along, Math.sin(turn)).normalize();
    return horizontal.multiplyScalar(Math.cos(rise)).setY(Math.sin(rise));
  }

  /**
   * Places the camera so that every corner of the take's box is inside the view: for a corner p
   * (relative to the box centre) the camera at distance d along the view direction b sees it at
   * depth d - p.b, so it fits when |p.right| and |p.up| are within the half-view times that depth.
   */
  private frameTake(back = this.viewDirection()): void {
    const centre = this.takeBox.getCenter(new THREE.Vector3());
    const right = new THREE.Vector3().crossVectors(new THREE.Vector3(0, 1, 0), back).normalize();
    const up = new THREE.Vector3().crossVectors(back, right);
    const halfV = Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2)) * FRAME_MARGIN;
    const halfH = halfV * this.camera.aspect;
    let distance = 2;
    for (const corner of boxCorners(this.takeBox)) {
      const p = corner.sub(centre);
      distance = Math.max(distance, Math.max(Math.abs(p.dot(right)) / halfH, Math.abs(p.dot(up)) / halfV) + p.dot(back));
    }
    this.controls!.target.copy(centre);
    this.camera.position.copy(centre).addScaledVector(back, distance);
    this.camera.far = Math.max(500, distance * 4);
    this.camera.updateProjectionMatrix();
  }

  /**
   * Where the performer faces at frame f, horizontally: square to the line from their left hip to
   * their right (else shoulder to shoulder); +Z, the files' usual front, when neither is known.
   */
  private facing(f: number): THREE.Vector3 {
    const motion = this.motion!;
    const index = (key: string) => motion.info.joints.findIndex((j) => j.name === motion.info.keyJoints[key]);
    for (const [left, right] of [
      ['lfemur', 'rfemur'],
      ['lhumerus', 'rhumerus'],
    ]) {
      const [l, r] = [index(left), index(right)];
      if (l < 0 || r < 0) continue;
      const across = this.point(motion.frames.origins, f, r, new THREE.Vector3()).sub(
        this.point(motion.frames.origins, f, l, new THREE.Vector3()),
      );
      across.y = 0;
      if (!(across.lengthSq() > 1e-8)) continue;
      // Facing +Z with +Y up, the right hip is towards -X: forward = up x (right - left).
      return new THREE.Vector3().crossVectors(new THREE.Vector3(0, 1, 0), across).normalize();
    }
    return new THREE.Vector3(0, 0, 1);
  }

  /** The root's path over the take, on the floor (a line through at most PATH_POINTS frames). */
  private makePath(): void {
    const motion = this.motion!;
    const stride = Math.max(1, Math.ceil(motion.info.frames / PATH_POINTS));
    const points: number[] = [];
    const p = new THREE.Vector3();
    for (let f = 0; f < motion.info.frames; f += stride) {
      this.point(motion.frames.origins, f, 0, p);
      if (Number.isFinite(p.x + p.z)) points.push(p.x, this.floor + 0.002, p.z);
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    this.path = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: PATH_COLOUR, transparent: true, opacity: 0.75 }));
    this.path.visible = this.showPath;
    this.path.frustumCulled = false;
    this.scene.add(this.path);
  }

  /** The point the camera looks at when following: above the root, at half a person's height. */
  private rootTarget(f: number, out: THREE.Vector3): THREE.Vector3 {
    this.point(this.motion!.frames.origins, f, 0, out);
    out.y = this.floor + HUMAN_HEIGHT * 0.5; // across the floor, not up and down with every step
    return out;
  }

  private followRootAt(f: number): void {
    if (!this.motion || !this.controls) return;
    this.rootTarget(f, this.followTarget);
    if (this.followAnimating) return;
    this.followAnimating = true;
    let last = performance.now();
    const step = (now: number) => {
      const controls = this.controls!;
      const ease = 1 - Math.exp(-Math.max(0, now - last) / 1000 / FOLLOW_EASE_SECONDS);
      last = now;
      const offset = this.camera.position.clone().sub(controls.target);
      controls.target.lerp(this.followTarget, ease);
      if (this.followOffset) offset.lerp(this.followOffset, ease);
      this.camera.position.copy(controls.target).add(offset);
      controls.update();
      this.requestRender();
      const settled =
        controls.target.distanceTo(this.followTarget) < 1e-3 && (!this.followOffset || offset.distanceTo(this.followOffset) < 1e-3);
      if (settled) this.followOffset = null;
      if (this.follow && !settled) requestAnimationFrame(step);
      else this.followAnimating = false;
    };
    requestAnimationFrame(step);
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

  /** Unit scale and up axis from the first pose; then the take's box, floor and path. */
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
    this.measureTake(Math.max(1, Math.floor(motion.info.frames / 400)));
  }

  /**
   * The box of every sampled pose (its bottom is the floor: a jump must not sink the grid), the
   * main horizontal direction of the root's path (the principal axis of its positions), and a grid
   * under all of it.
   */
  private measureTake(stride: number): void {
    const motion = this.motion!;
    const n = motion.info.joints.length;
    const p = new THREE.Vector3();
    this.takeBox.makeEmpty();
    let count = 0,
      mx = 0,
      mz = 0,
      sxx = 0,
      sxz = 0,
      szz = 0;
    for (let f = 0; f < motion.info.frames; f += stride) {
      for (let j = 0; j < n; j++) {
        for (const array of [motion.frames.origins, motion.frames.tips]) {
          this.point(array, f, j, p);
          if (Number.isFinite(p.x + p.y + p.z)) this.takeBox.expandByPoint(p);
        }
      }
      this.point(motion.frames.origins, f, 0, p);
      if (!Number.isFinite(p.x + p.z)) continue;
      // Welford's running covariance of the root's (x, z).
      count++;
      const dx = p.x - mx,
        dz = p.z - mz;
      mx += dx / count;
      mz += dz / count;
      sxx += dx * (p.x - mx);
      sxz += dx * (p.z - mz);
      szz += dz * (p.z - mz);
    }
    if (this.takeBox.isEmpty())
      this.takeBox.setFromCenterAndSize(new THREE.Vector3(0, HUMAN_HEIGHT / 2, 0), new THREE.Vector3(1, HUMAN_HEIGHT, 1));
    this.floor = this.takeBox.min.y;
    const angle = 0.5 * Math.atan2(2 * sxz, sxx - szz);
    this.takeAxis.set(Math.cos(angle), 0, Math.sin(angle));
    const size = this.takeBox.getSize(new THREE.Vector3());
    const centre = this.takeBox.getCenter(new THREE.Vector3());
    const span = Math.max(20, 2 * Math.ceil(Math.max(size.x, size.z) / 2) + 10);
    this.scene.remove(this.grid);
    this.grid.dispose();
    this.grid = new THREE.GridHelper(span, Math.min(span * 2, 400), 0x4a6275, 0x24323f); // half-metre cells, up to 400
    this.grid.position.set(Math.round(centre.x), this.floor - JOINT_RADIUS, Math.round(centre.z));
    this.scene.add(this.grid);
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

function boxCorners(box: THREE.Box3): THREE.Vector3[] {
  const corners: THREE.Vector3[] = [];
  for (const x of [box.min.x, box.max.x])
    for (const y of [box.min.y, box.max.y]) for (const z of [box.min.z, box.max.z]) corners.push(new THREE.Vector3(x, y, z));
  return corners;
}
