/**
 * The yardstick of `npm run bench:startup`: the lesson's first picture built the usual way with
 * three.js — a box, the same colour PNG and DXT1 normal map (DDSLoader), MeshLambertMaterial, one
 * directional light, on a canvas of the lab's size with the lab's multisampling — rendered once,
 * when both textures have arrived. `window.firstFrameAt` is
 * set right after that render call returns, the moment the lab's own `firstFrameAt` marks.
 * Built apart from the site (bench/three-startup/vite.config.ts): it is never part of the lesson.
 */
import { BoxGeometry, DirectionalLight, AmbientLight, Mesh, MeshLambertMaterial, PerspectiveCamera, Scene, SRGBColorSpace, TextureLoader, WebGLRenderer, Vector2 } from 'three';
import { DDSLoader } from 'three/examples/jsm/loaders/DDSLoader.js';

declare global {
  interface Window {
    firstFrameAt?: number;
  }
}

const canvas = document.getElementById('view') as HTMLCanvasElement;
// The lab's canvas: the same size, multisampled as the lab's is.
const renderer = new WebGLRenderer({ canvas, antialias: true });
performance.mark('three:context');
const scene = new Scene();
const camera = new PerspectiveCamera(45, canvas.width / canvas.height, 0.1, 100);
camera.position.set(2.2, 1.6, 3);
camera.lookAt(0, 0, 0);
scene.add(new AmbientLight(0xffffff, 0.15));
const light = new DirectionalLight(0xffffff, 1);
light.position.set(1, 2, 3);
scene.add(light);

const assets = new URL('../assets/', document.baseURI);
const [colour, normals] = await Promise.all([
  new TextureLoader().loadAsync(new URL('stone-color.png', assets).href),
  new DDSLoader().loadAsync(new URL('wavy-bc1.dds', assets).href),
]);
colour.colorSpace = SRGBColorSpace;
const material = new MeshLambertMaterial({ map: colour, normalMap: normals, normalScale: new Vector2(1, 1) });
scene.add(new Mesh(new BoxGeometry(1.4, 1.4, 1.4), material));
performance.mark('three:textures');
renderer.render(scene, camera);
window.firstFrameAt = performance.now();
