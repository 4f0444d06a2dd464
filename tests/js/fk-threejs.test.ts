// Forward kinematics cross-check against three.js's BVHLoader, the reference most web viewers
// use: its bones' world positions, animated with an AnimationMixer at each frame's time, must
// equal our joint origins (and End Site tips) within 1e-4 of the skeleton's height.
import { readFileSync } from 'node:fs';
import { AnimationMixer, Bone, LoopOnce, PropertyBinding, SkeletonHelper, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { describe, expect, test } from 'vitest';

import { dataPath, haveData, loadCase, module, motionCases, noDataMessage } from './wasm-support';

const bvhCases = motionCases().filter((c) => c.motion.startsWith('bvh11_cmu131/') || c.motion.startsWith('bvh_parser_samples_20tab/'));

// Deterministic "random" frames (a small LCG), so failures reproduce.
function sampleFrames(frames: number, count: number): number[] {
  const picked = new Set([0, Math.floor((frames - 1) / 2), frames - 1]);
  let state = 12345;
  while (picked.size < Math.min(frames, 3 + count)) {
    state = (state * 1103515245 + 12345) % 2147483648;
    picked.add(state % frames);
  }
  return [...picked].sort((a, b) => a - b);
}

interface ThreeRig {
  frames: number;
  frameTime: number;
  joints: Bone[]; // non-End-Site bones in file order (our joints' order)
  endSites: Map<Bone, Bone>; // joint bone -> its End Site bone
  setFrame(frame: number): void;
}

function threeRig(text: string): ThreeRig {
  const { skeleton, clip } = new BVHLoader().parse(text);
  const frameTime = Number(/Frame Time:\s*([^\s]+)/.exec(text)![1]);
  const frames = Number(/Frames:\s*(\d+)/.exec(text)![1]);
  // Track names are "<bone>.<property>"; PropertyBinding reserves ':' (Mixamo "mixamorig:Hips")
  // and '.', so bones and tracks are renamed alike before binding.
  const sanitized = new Map<string, string>();
  for (const bone of skeleton.bones) {
    if (bone.name === 'ENDSITE') continue;
    const safe = PropertyBinding.sanitizeNodeName(bone.name);
    sanitized.set(bone.name, safe);
  }
  const joints = skeleton.bones.filter((b) => b.name !== 'ENDSITE');
  const originalNames = joints.map((b) => b.name);
  joints.forEach((bone) => (bone.name = sanitized.get(bone.name)!));
  for (const track of clip.tracks) {
    const dot = track.name.lastIndexOf('.');
    track.name = sanitized.get(track.name.slice(0, dot))! + track.name.slice(dot);
  }
  joints.forEach((bone, i) => (bone.userData.fileName = originalNames[i]));
  const endSites = new Map<Bone, Bone>();
  for (const bone of skeleton.bones) if (bone.name === 'ENDSITE' && bone.parent instanceof Bone) endSites.set(bone.parent, bone);

  // As three.js's own BVH example: the mixer binds to a SkeletonHelper holding the skeleton.
  const helper = new SkeletonHelper(skeleton.bones[0]);
  (helper as unknown as { skeleton: unknown }).skeleton = skeleton;
  const mixer = new AnimationMixer(helper);
  // Played once and held: a looping action wraps the last frame's time back to frame 0.
  const action = mixer.clipAction(clip).setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  return {
    frames,
    frameTime,
    joints,
    endSites,
    setFrame(frame) {
      action.reset().play();
      mixer.setTime(frame * frameTime);
      skeleton.bones[0].updateMatrixWorld(true);
    },
  };
}

describe.skipIf(!haveData)('FK equals three.js BVHLoader', () => {
  test.each(bvhCases.map((c) => [c.motion, c] as const))('%s', async (_name, c) => {
    const m = await module();
    const text = readFileSync(dataPath(c.motion), 'latin1');
    const rig = threeRig(text);
    const motion = await loadCase(m, c);
    try {
      const info = motion.info();
      expect(info.frames).toBe(rig.frames);
      expect(info.joints.map((j) => j.name)).toEqual(rig.joints.map((b) => b.userData.fileName));
      const tolerance = 1e-4 * motion.restHeight();
      expect(tolerance).toBeGreaterThan(0);
      const { tips } = motion.frames();
      const jointCount = info.joints.length;
      const world = new Vector3();
      let worst = 0;
      let checked = 0;
      for (const frame of sampleFrames(rig.frames, 5)) {
        rig.setFrame(frame);
        const ours = motion.positions(frame).joints;
        rig.joints.forEach((bone, j) => {
          bone.getWorldPosition(world);
          const p = ours[j].position;
          worst = Math.max(worst, Math.abs(world.x - p[0]), Math.abs(world.y - p[1]), Math.abs(world.z - p[2]));
          const endSite = rig.endSites.get(bone);
          if (endSite) {
            endSite.getWorldPosition(world);
            const at = (frame * jointCount + j) * 3;
            worst = Math.max(worst, Math.abs(world.x - tips[at]), Math.abs(world.y - tips[at + 1]), Math.abs(world.z - tips[at + 2]));
          }
          checked++;
        });
      }
      expect(checked).toBeGreaterThan(0);
      expect(worst, `largest difference ${worst} (tolerance ${tolerance})`).toBeLessThanOrEqual(tolerance);
    } finally {
      motion.dispose();
    }
  });
});

if (!haveData) describe('FK equals three.js BVHLoader', () => test.skip(noDataMessage, () => {}));
