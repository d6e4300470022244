/**
 * The same scene in three.js, as an independent reference for the lesson's hand-built pipeline:
 * the lesson's cube (its positions, UVs and normals), MikkTSpace tangents (three.js's port),
 * the same colour texture and uncompressed normal map, a Lambert material lit by the same
 * ambient + directional light, the same camera, sRGB output. Then the pixel difference to our
 * renderer's image and the ratio of frame times, both timed the same way (src/gl/gpu-timer.ts,
 * over the same number of frames). Loaded only when asked for.
 */
import { vec3 } from 'gl-matrix';
import { ASSETS } from '../assets/manifest';
import { directionFromAngles } from '../scene/camera';
import type { Renderer } from '../scene/renderer';
import type { Scene } from '../scene/scene';
import { timeDraws, type TimingMethod } from '../gl/gpu-timer';
import { createCube } from '../mesh/cube';
import { computeFaceFrames } from '../mesh/face-tangents';

export interface ThreeComparison {
  width: number;
  height: number;
  /** Mean absolute difference over all channels of all pixels, in 8-bit levels. */
  meanLevelDifference: number;
  /** Share of pixels where some channel differs by more than 8 levels. */
  differingPixels: number;
  oursMs: number;
  threeMs: number;
  /** threeMs / oursMs. */
  frameTimeRatio: number;
  /** How both were timed (the same way for both: GPU timer queries where the browser has them). */
  method: TimingMethod;
  frames: number;
}

async function image(name: string): Promise<ImageBitmap> {
  const response = await fetch(new URL(`assets/${name}`, document.baseURI));
  return createImageBitmap(await response.blob(), { colorSpaceConversion: 'none', premultiplyAlpha: 'none', imageOrientation: 'flipY' });
}

function pixelsOf(gl: WebGL2RenderingContext, width: number, height: number): Uint8Array {
  const pixels = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
  return pixels;
}

/** ms per frame over `frames` frames, after one warm-up frame; the same method for both renderers. */
async function frameTime(gl: WebGL2RenderingContext, frames: number, draw: () => void): Promise<{ ms: number; method: TimingMethod }> {
  draw();
  const timing = await timeDraws(gl, () => {
    for (let i = 0; i < frames; i++) draw();
  });
  return { ms: timing.ms / frames, method: timing.method };
}

export async function compareWithThree(ours: Renderer, scene: Scene, options: { frames?: number } = {}): Promise<ThreeComparison> {
  const frames = options.frames ?? 20;
  const three = await import('three');
  const { computeMikkTSpaceTangents } = await import('three/examples/jsm/utils/BufferGeometryUtils.js');
  const MikkTSpace = await import('three/examples/jsm/libs/mikktspace.module.js');
  await MikkTSpace.ready;

  const width = ours.gl.drawingBufferWidth;
  const height = ours.gl.drawingBufferHeight;
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const renderer = new three.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.outputColorSpace = three.SRGBColorSpace;
  renderer.toneMapping = three.NoToneMapping;

  const cube = createCube();
  const frameData = computeFaceFrames(cube);
  const geometry = new three.BufferGeometry();
  geometry.setAttribute('position', new three.BufferAttribute(cube.positions, 3));
  geometry.setAttribute('normal', new three.BufferAttribute(frameData.normals, 3));
  geometry.setAttribute('uv', new three.BufferAttribute(cube.uvs, 2));
  geometry.setIndex(new three.BufferAttribute(cube.indices, 1));
  // Our UVs have v up in the picture, as MikkTSpace expects without three.js's glTF flip.
  const withTangents = computeMikkTSpaceTangents(geometry.toNonIndexed(), MikkTSpace, false);

  const [colour, normals] = await Promise.all([image(ASSETS.colour), image(ASSETS.normalSource)]);
  const map = new three.Texture(colour);
  map.colorSpace = three.SRGBColorSpace;
  map.flipY = false; // flipped already, as our renderer does
  map.needsUpdate = true;
  const normalMap = new three.Texture(normals);
  normalMap.colorSpace = three.NoColorSpace;
  normalMap.flipY = false;
  normalMap.needsUpdate = true;

  // Ours: albedo × (a + (1 − a) · max(N·L, 0)), a = 0.12. three's Lambert is albedo / π × irradiance
  // (BRDF_Lambert), so each light's intensity carries a factor π.
  const material = new three.MeshLambertMaterial({ map, normalMap });
  const mesh = new three.Mesh(withTangents, material);
  const world = new three.Scene();
  world.background = new three.Color().setRGB(0.07, 0.08, 0.1, three.SRGBColorSpace);
  world.add(mesh);
  world.add(new three.AmbientLight(0xffffff, 0.12 * Math.PI));
  const light = new three.DirectionalLight(0xffffff, 0.88 * Math.PI);
  const l = directionFromAngles(vec3.create(), scene.view.lightAzimuth, scene.view.lightElevation);
  light.position.set(l[0], l[1], l[2]);
  world.add(light);
  const camera = new three.PerspectiveCamera(40, width / height, 0.1, 100);
  const eye = vec3.scale(vec3.create(), directionFromAngles(vec3.create(), scene.view.yaw, scene.view.pitch), scene.view.distance);
  camera.position.set(eye[0], eye[1], eye[2]);
  camera.lookAt(0, 0, 0);

  const threeGl = renderer.getContext() as WebGL2RenderingContext;
  const threeTime = await frameTime(threeGl, frames, () => renderer.render(world, camera));
  renderer.render(world, camera);
  const theirs = pixelsOf(threeGl, width, height);

  const frame = ours.offscreen.frame();
  const oursTime = await frameTime(ours.gl, frames, frame.draw);
  // Our canvas may not keep its drawing buffer: draw once more and read in the same task.
  frame.draw();
  const mine = pixelsOf(ours.gl, width, height);
  let sum = 0;
  let differing = 0;
  for (let p = 0; p < width * height; p++) {
    let worst = 0;
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(mine[4 * p + c] - theirs[4 * p + c]);
      sum += d;
      if (d > worst) worst = d;
    }
    if (worst > 8) differing++;
  }
  renderer.dispose();
  geometry.dispose();
  withTangents.dispose();
  map.dispose();
  normalMap.dispose();
  material.dispose();
  return {
    width,
    height,
    meanLevelDifference: sum / (width * height * 3),
    differingPixels: differing / (width * height),
    oursMs: oursTime.ms,
    threeMs: threeTime.ms,
    frameTimeRatio: threeTime.ms / oursTime.ms,
    method: oursTime.method === threeTime.method ? oursTime.method : 'cpu-readback',
    frames,
  };
}
