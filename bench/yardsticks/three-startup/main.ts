/**
 * The yardstick of `npm run bench:startup`: the lesson's first picture built the usual way with
 * three.js — a box, the same colour PNG and DXT1 normal map (DDSLoader), MeshLambertMaterial, one
 * directional light, on a canvas of the lab's size with the lab's multisampling — rendered once,
 * when both textures have arrived. `window.firstFrameAt` is
 * set right after that render call returns, the moment the lab's own `firstFrameAt` marks.
 * Built apart from the site (bench/yardsticks/three-startup/vite.config.ts): it is never part of the lesson.
 */
import { TextureLoader, WebGLRenderer } from 'three';
import { DDSLoader } from 'three/examples/jsm/loaders/DDSLoader.js';
import { addLessonCube, lessonScene } from './lesson-cube';

declare global {
  interface Window {
    firstFrameAt?: number;
  }
}

const canvas = document.getElementById('view') as HTMLCanvasElement;
// The lab's canvas: the same size, multisampled as the lab's is.
const renderer = new WebGLRenderer({ canvas, antialias: true });
performance.mark('three:context');
const { scene, camera } = lessonScene(canvas.width / canvas.height);

const assets = new URL('../assets/', document.baseURI);
const [colour, normals] = await Promise.all([
  new TextureLoader().loadAsync(new URL('stone-color.png', assets).href),
  new DDSLoader().loadAsync(new URL('wavy-bc1.dds', assets).href),
]);
addLessonCube(scene, colour, normals);
performance.mark('three:textures');
renderer.render(scene, camera);
window.firstFrameAt = performance.now();
