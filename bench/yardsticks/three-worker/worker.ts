/**
 * The Worker of bench/yardsticks/three-worker: bench/yardsticks/three-startup's scene (its lesson-cube.ts), on an
 * OffscreenCanvas. The colour PNG comes through ImageBitmapLoader (no DOM images in a Worker),
 * turned over as TextureLoader's image would be by the texture's flipY.
 */
import { CanvasTexture, ImageBitmapLoader, WebGLRenderer } from 'three';
import { DDSLoader } from 'three/examples/jsm/loaders/DDSLoader.js';
import { addLessonCube, lessonScene } from '../three-startup/lesson-cube';

self.onmessage = async (event: MessageEvent<{ canvas: OffscreenCanvas; assets: string }>) => {
  const { canvas, assets } = event.data;
  const renderer = new WebGLRenderer({ canvas, antialias: true });
  const { scene, camera } = lessonScene(canvas.width / canvas.height);
  const images = new ImageBitmapLoader();
  images.setOptions({ imageOrientation: 'flipY' });
  const [bitmap, normals] = await Promise.all([
    images.loadAsync(new URL('stone-color.png', assets).href),
    new DDSLoader().loadAsync(new URL('wavy-bc1.dds', assets).href),
  ]);
  const colour = new CanvasTexture(bitmap);
  colour.flipY = false; // turned over on decoding already: an ImageBitmap cannot be flipped on upload
  addLessonCube(scene, colour, normals);
  renderer.render(scene, camera);
  (self as unknown as Worker).postMessage({ renderedAt: performance.timeOrigin + performance.now() });
};
