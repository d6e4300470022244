/**
 * Camera and light from the scene's view, with gl-matrix (column-major, right-handed,
 * NDC z in [−1, 1] as WebGL's perspectiveNO expects). Y is up.
 */
import { mat4, vec3 } from 'gl-matrix';
import type { View } from './scene';

const DEG = Math.PI / 180;

/** Unit vector at `azimuth` degrees around +Y (0° is +Z, 90° is +X) and `elevation` degrees above the XZ plane. */
export function directionFromAngles(out: vec3, azimuthDegrees: number, elevationDegrees: number): vec3 {
  const az = azimuthDegrees * DEG;
  const el = elevationDegrees * DEG;
  return vec3.set(out, Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az));
}

/** World-space direction towards the light. */
export function lightDirection(out: vec3, view: View): vec3 {
  return directionFromAngles(out, view.lightAzimuth, view.lightElevation);
}

/** Where the orbiting camera is, world space. */
export function eyePosition(out: vec3, view: View): vec3 {
  directionFromAngles(out, view.yaw, view.pitch);
  return vec3.scale(out, out, view.distance);
}

const eye = vec3.create();
const origin = vec3.fromValues(0, 0, 0);
const up = vec3.fromValues(0, 1, 0);
const viewMatrix = mat4.create();
const projection = mat4.create();

/** projection × view for a camera orbiting the origin. `aspect` is width / height. */
export function viewProjection(out: mat4, view: View, aspect: number, fovYDegrees = 40): mat4 {
  directionFromAngles(eye, view.yaw, view.pitch);
  vec3.scale(eye, eye, view.distance);
  mat4.lookAt(viewMatrix, eye, origin, up);
  mat4.perspectiveNO(projection, fovYDegrees * DEG, aspect > 0 && Number.isFinite(aspect) ? aspect : 1, 0.1, 100);
  return mat4.multiply(out, projection, viewMatrix);
}
