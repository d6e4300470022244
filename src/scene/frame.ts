/**
 * One frame of a scene, in two halves: the plan (pure: the passes with their #defines and their
 * program-cache keys, computed once per change of scene or shader) and the drawing (the GL calls
 * of every pass into whatever framebuffer is bound, given programs and textures that are ready).
 */
import { mat3, mat4, vec3 } from 'gl-matrix';
import { defineLines } from '../shader/compose';
import { CUBE_FRAGMENT, type ShaderFile } from '../shader/lesson-shaders';
import { eyePosition, lightDirection, viewProjection } from './camera';
import type { DifferenceView } from './difference-view';
import type { GpuResources } from './gpu-resources';
import { geometryFor, normalMatrixOf, type DrawItem } from '../mesh/scene-meshes';
import { levelValue } from './levels';
import { ProgramCache, type ProgramEntry, type ProgramLookup } from './program-cache';
import { planDifference, planPasses, type DebugChannel, type Effects, type Pass, type Scene, type View } from './scene';
import type { PassTextures } from './texture-cache';

/** The light the lesson adds everywhere, so faces turned away from the light are not black. */
export const AMBIENT = 0.12;

export interface PlannedPass extends Pass {
  /** The #define text: the program cache's key for the defines. */
  key: string;
}

/** The passes of a scene with their program-cache keys for one fragment shader. */
export interface FramePlan {
  passes: PlannedPass[];
  keys: string[];
  /** The difference view's second frame (src/scene/scene.ts, planDifference), or null when it is off. */
  reference: { passes: PlannedPass[]; keys: string[]; scale: number } | null;
  /**
   * With a debug channel on (its passes drawn by the lab's shader, `fragmentOf`): the passes the
   * page's own fragment shader draws without it, never drawn, looked up for what the page says
   * about that text (its errors, warnings, whether the step's shader stands in); else null.
   */
  page?: { passes: PlannedPass[]; keys: string[] } | null;
}

/**
 * The fragment shader a pass draws with: the page's (the editor's text), except for a debug
 * channel, which the lab's own shader always draws (shaders/cube.frag as shipped): a step's
 * shader or a student's text has no DEBUG_VIEW, and the channels show the mesh and the map as
 * the lab reads them, whatever the editor holds.
 */
export function fragmentOf(pass: Pass, fragment: ShaderFile): ShaderFile {
  return pass.defines.DEBUG_VIEW ? CUBE_FRAGMENT : fragment;
}

/** What a frame needs, all present: the textures and meshes, and the program lookups of each pass. */
export interface Ready {
  textures: PassTextures[];
  items: readonly DrawItem[];
  lookups: ProgramLookup[];
  /** The programs that built, in pass order; fewer than `lookups` when a pass has none to draw with. */
  programs: ProgramEntry[];
  /** The same for the difference view's reference frame, when the plan has one, with what draws their difference. */
  reference?: Ready & { difference: DifferenceView };
  /** The lookups of the plan's `page` passes (a debug channel on): what the page says about its own text. */
  page?: { passes: readonly Pass[]; lookups: ProgramLookup[] };
}

/** A frame of the scene with extra defines, ready to draw into whatever framebuffer is bound. */
export interface Frame {
  gl: WebGL2RenderingContext;
  width: number;
  height: number;
  draw: () => void;
}

export interface FrameOptions {
  /** Defines every pass gets on top of its own (an accuracy variant, FLOAT_TARGET, GBUFFER). */
  defines?: Readonly<Record<string, boolean>>;
  /** Another choice of maps for this frame only (the loupe draws each side's map over the whole frame). */
  maps?: Scene['maps'];
  /** Clear to transparent black, which no shaded pixel can be mistaken for (measurement targets). */
  transparent?: boolean;
  /** Draw the difference view when the scene has it on, as the canvas shows it (the loupe); measurements leave it off. */
  differenceView?: boolean;
  /** The debug channel to draw (the loupe: the scene's, as the canvas shows it); none by default: measurements measure the shading. */
  debug?: DebugChannel | null;
  /** Effects and a camera for this frame only (a measurement's poses, with and without an effect); absent: the scene's. */
  effects?: Partial<Effects>;
  view?: View;
  /** The frame's size in pixels (a supersampled reference); absent: the canvas's. The aspect decides the projection. */
  size?: { width: number; height: number };
}

/**
 * The scene's passes, each with `extra` defines on top of its own, keyed for `fragment`; with
 * `differenceView`, also the reference frame the difference view compares them with.
 */
export function planFrame(
  scene: Scene,
  fragment: ShaderFile,
  extra: Readonly<Record<string, boolean>> | null,
  differenceView = false,
): FramePlan {
  const planned = (passes: Pass[]) => {
    const out = passes.map((pass) => {
      const defines = extra ? { ...pass.defines, ...extra } : pass.defines;
      return { ...pass, defines, key: defineLines(defines).join('\n') };
    });
    return { passes: out, keys: out.map((pass) => ProgramCache.keyOf(pass, fragmentOf(pass, fragment))) };
  };
  const reference = differenceView ? planDifference(scene) : null;
  return {
    ...planned(planPasses(scene)),
    reference: reference ? { ...planned(reference), scale: scene.differenceScale } : null,
    page: scene.debug ? planned(planPasses({ ...scene, debug: null })) : null,
  };
}

/** Matrices a frame computes, held so drawing allocates nothing. */
export interface DrawScratch {
  viewProjection: mat4;
  normalMatrix: mat3;
  light: vec3;
  eye: vec3;
}

export function createDrawScratch(): DrawScratch {
  return { viewProjection: mat4.create(), normalMatrix: mat3.create(), light: vec3.create(), eye: vec3.create() };
}

export interface DrawTarget {
  view: View;
  shininess: number;
  /** A brought model's normalTexture.scale (read by passes that declare NORMAL_SCALE); 1 when absent. */
  normalScale?: number;
  /** The normal map's anisotropic filtering (1 or absent: off). */
  anisotropy?: number;
  width: number;
  height: number;
  transparent: boolean;
  /**
   * Only the frame's pixel (x, y) (y from the bottom), drawn into column `cell` of the bound
   * framebuffer's first row and nothing else cleared: the loupe's numbers, one cell per probe.
   */
  pixel?: { x: number; y: number; cell: number };
}

/** What a frame of `scene` is drawn with, into a target of that size. */
export function drawTargetOf(scene: Scene, width: number, height: number, transparent: boolean): DrawTarget {
  const { view, shininess, normalScale, anisotropy } = scene;
  return { view, shininess, normalScale, anisotropy, width, height, transparent };
}

/**
 * Draws a planned frame into the bound framebuffer: its passes, or, when the plan has the
 * difference view's reference (and `ready` has what it needs), the difference of the two frames.
 * Returns whether it drew the difference view.
 */
export function drawFrame(gpu: GpuResources, plan: FramePlan, ready: Ready, target: DrawTarget, scratch: DrawScratch): boolean {
  const reference = plan.reference;
  const referenceReady = ready.reference;
  if (!reference || !referenceReady) {
    drawPasses(gpu, plan.passes, ready, target, scratch);
    return false;
  }
  referenceReady.difference.draw(
    target,
    reference.scale,
    () => drawPasses(gpu, plan.passes, ready, target, scratch),
    () => drawPasses(gpu, reference.passes, referenceReady, target, scratch),
  );
  return true;
}

/**
 * Draws every pass into the bound framebuffer, each scissored to its strip of the canvas, with
 * only the textures it reads bound (unit 0 colour, 1 normals, 2 error, 5 the kept length).
 */
export function drawPasses(
  gpu: GpuResources,
  passes: readonly PlannedPass[],
  ready: Ready,
  target: DrawTarget,
  scratch: DrawScratch,
): void {
  const { gl } = gpu;
  const { width, height, pixel } = target;
  // One pixel: the frame's viewport shifted so that pixel lands on its cell, and only the cell scissored in.
  gl.viewport(pixel ? pixel.cell - pixel.x : 0, pixel ? -pixel.y : 0, width, height);
  if (pixel) {
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(pixel.cell, 0, 1, 1);
  } else gl.disable(gl.SCISSOR_TEST);
  if (target.transparent) gl.clearColor(0, 0, 0, 0);
  else gl.clearColor(0.07, 0.08, 0.1, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST);
  gl.enable(gl.CULL_FACE);
  gl.enable(gl.SCISSOR_TEST);
  viewProjection(scratch.viewProjection, target.view, width / Math.max(1, height));
  lightDirection(scratch.light, target.view);
  eyePosition(scratch.eye, target.view);
  passes.forEach((pass, i) => {
    const built = ready.programs[i];
    const x0 = Math.round(pass.from * width);
    const x1 = Math.round(pass.to * width);
    if (pixel && (pixel.x < x0 || pixel.x >= x1)) return;
    if (pixel) gl.scissor(pixel.cell, 0, 1, 1);
    else gl.scissor(x0, 0, x1 - x0, height);
    gl.useProgram(built.program);
    const u = built.uniforms;
    gl.uniformMatrix4fv(u.get('u_viewProjection') ?? null, false, scratch.viewProjection);
    gl.uniform3fv(u.get('u_lightDirection') ?? null, scratch.light);
    gl.uniform1f(u.get('u_ambient') ?? null, AMBIENT);
    gl.uniform3fv(u.get('u_cameraPosition') ?? null, scratch.eye);
    gl.uniform1f(u.get('u_shininess') ?? null, target.shininess);
    gl.uniform1f(u.get('u_normalScale') ?? null, target.normalScale ?? 1);
    // The side's forced level or bias (src/scene/levels.ts): its program declares one of them, or neither.
    gl.uniform1f(u.get('u_level') ?? null, levelValue(pass.level));
    gl.uniform1f(u.get('u_lodBias') ?? null, levelValue(pass.level));
    if (pass.reads.colour) gpu.bind('colour', gpu.colour?.texture ?? null);
    if (pass.reads.normalMap) {
      const normalMap = ready.textures[i].normalMap;
      gpu.bind('normals', normalMap?.texture ?? null);
      // Set on every bind: the texture keeps it, and another frame may have asked for another degree.
      if (normalMap) gpu.filterAnisotropic(target.anisotropy ?? 1);
      // Not in pass.uniforms: only the lab's shader honours a map kept top row first (src/gl/texture.ts).
      gl.uniform1i(u.get('u_normalRowsTopDown') ?? null, normalMap?.rowsTopDown ? 1 : 0);
    }
    if (pass.reads.errorImage) gpu.bind('error', ready.textures[i].errorImage?.texture ?? null);
    if (pass.reads.normalLength) {
      // Filtered as the map is, so that both are read at the same level.
      const lengths = ready.textures[i].normalLength;
      gpu.bind('lengths', lengths?.texture ?? null);
      if (lengths) gpu.filterAnisotropic(target.anisotropy ?? 1);
    }
    for (const item of ready.items) {
      gl.uniformMatrix4fv(u.get('u_model') ?? null, false, item.model);
      // A mirroring model matrix (a glTF node scaled by −1) turns the triangles' winding over.
      gl.frontFace(mat4.determinant(item.model) < 0 ? gl.CW : gl.CCW);
      const normal = u.get('u_normalMatrix');
      if (normal) gl.uniformMatrix3fv(normal, false, normalMatrixOf(scratch.normalMatrix, item.model));
      gpu.geometries.mesh(geometryFor(item, pass.tangents)).draw();
    }
  });
  gl.frontFace(gl.CCW);
  gl.disable(gl.SCISSOR_TEST);
}
