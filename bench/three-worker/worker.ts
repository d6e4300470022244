/**
 * The Worker of bench/three-worker: bench/three-startup's scene, on an OffscreenCanvas. The
 * colour PNG comes through ImageBitmapLoader (no DOM images in a Worker), turned over as
 * TextureLoader's image would be by the texture's flipY.
 */
import { AmbientLight, BoxGeometry, CanvasTexture, DirectionalLight, ImageBitmapLoader, Mesh, MeshLambertMaterial, PerspectiveCamera, Scene, SRGBColorSpace, Vector2, WebGLRenderer } from 'three';
import { DDSLoader } from 'three/examples/jsm/loaders/DDSLoader.js';

self.onmessage = async (event: MessageEvent<{ canvas: OffscreenCanvas; assets: string }>) => {
  const { canvas, assets } = event.data;
  const renderer = new WebGLRenderer({ canvas, antialias: true });
  const scene = new Scene();
  const camera = new PerspectiveCamera(45, canvas.width / canvas.height, 0.1, 100);
  camera.position.set(2.2, 1.6, 3);
  camera.lookAt(0, 0, 0);
  scene.add(new AmbientLight(0xffffff, 0.15));
  const light = new DirectionalLight(0xffffff, 1);
  light.position.set(1, 2, 3);
  scene.add(light);
  const images = new ImageBitmapLoader();
  images.setOptions({ imageOrientation: 'flipY' });
  const [bitmap, normals] = await Promise.all([
    images.loadAsync(new URL('stone-color.png', assets).href),
    new DDSLoader().loadAsync(new URL('wavy-bc1.dds', assets).href),
  ]);
  const colour = new CanvasTexture(bitmap);
  colour.flipY = false; // turned over on decoding already: an ImageBitmap cannot be flipped on upload
  colour.colorSpace = SRGBColorSpace;
  const material = new MeshLambertMaterial({ map: colour, normalMap: normals, normalScale: new Vector2(1, 1) });
  scene.add(new Mesh(new BoxGeometry(1.4, 1.4, 1.4), material));
  renderer.render(scene, camera);
  (self as unknown as Worker).postMessage({ renderedAt: performance.timeOrigin + performance.now() });
};
