/**
 * The lesson's first picture as the three.js yardsticks of `npm run bench:startup` build it
 * (bench/yardsticks/three-startup on the main thread, bench/yardsticks/three-worker in a Worker): one camera, an
 * ambient and a directional light, and a box with the colour texture and the DXT1 normal map
 * under MeshLambertMaterial. One module, so that every yardstick draws the same scene.
 */
import {
  AmbientLight,
  BoxGeometry,
  DirectionalLight,
  Mesh,
  MeshLambertMaterial,
  PerspectiveCamera,
  Scene,
  SRGBColorSpace,
  Vector2,
  type Texture,
} from 'three';

/** The scene without the cube (made before the textures arrive) and its camera. */
export function lessonScene(aspect: number): { scene: Scene; camera: PerspectiveCamera } {
  const scene = new Scene();
  const camera = new PerspectiveCamera(45, aspect, 0.1, 100);
  camera.position.set(2.2, 1.6, 3);
  camera.lookAt(0, 0, 0);
  scene.add(new AmbientLight(0xffffff, 0.15));
  const light = new DirectionalLight(0xffffff, 1);
  light.position.set(1, 2, 3);
  scene.add(light);
  return { scene, camera };
}

/** The cube, once both textures are in (the colour is sRGB). */
export function addLessonCube(scene: Scene, colour: Texture, normals: Texture): void {
  colour.colorSpace = SRGBColorSpace;
  const material = new MeshLambertMaterial({ map: colour, normalMap: normals, normalScale: new Vector2(1, 1) });
  scene.add(new Mesh(new BoxGeometry(1.4, 1.4, 1.4), material));
}
