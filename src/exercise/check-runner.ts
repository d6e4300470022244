/**
 * "Check my shader": draws the student's shader, the step's solution and (when they differ)
 * the known mistakes from the same fixed poses into small float targets (src/gl/float-target.ts),
 * with the renderer's own programs, textures and meshes (`renderer.offscreen.lend`), never the canvas,
 * and compares them (src/exercise/compare.ts). Nothing is compared against a stored picture or
 * number: the reference is drawn here, now, by this GPU, from the maps on this page.
 *
 * A hostile text cannot take the page with it:
 * - a text longer than MAX_CHECK_CHARS is refused before anything is built;
 * - a text that does not compile, or whose loops might never end (the loop guard in the program
 *   cache, src/shader/loop-guard.ts), is answered with its first error in words;
 * - each pose is one small draw and its read-back, timed: a pose slower than the budget stops the
 *   check ("too slow"); between slices of poses the page gets its turn;
 * - a context lost during the check (a GPU that gave up on a draw, or WEBGL_lose_context in the
 *   tests) stops it with 'context-lost'; the renderer rebuilds everything when the context is
 *   back, and the student's text, which the check only reads, stays in the editor.
 *
 * Cost: the solution's renders are kept for the step being checked (dropped for another step or
 * other maps); a known mistake is drawn only while it could still be the closest one.
 */
import { mat4 } from 'gl-matrix';
import { readFloatTarget } from '../gl/float-target';
import { ShaderCompileError } from '../gl/program';
import type { UploadedTexture } from '../gl/texture';
import { AMBIENT, createDrawScratch, drawPasses, type PlannedPass } from '../scene/frame';
import type { GpuResources } from '../scene/gpu-resources';
import { mirroredQuads } from '../mesh/general-meshes';
import { cubeModel, lessonCube, type DrawItem } from '../mesh/scene-meshes';
import type { ProgramEntry } from '../scene/program-cache';
import type { Renderer, TextureSource } from '../scene/renderer';
import { DEFAULT_EFFECTS, DEFAULT_SHININESS, planPasses } from '../scene/scene';
import type { PassTextures } from '../scene/texture-cache';
import { defineLines } from '../shader/compose';
import type { NormalFormat } from '../texture/normal-formats/registry';
import {
  agrees,
  compareRenders,
  distance,
  heatMap,
  pixelDifference,
  TOLERANCE,
  type Comparison,
  type HeatImage,
  type Tolerance,
} from './compare';
import { mistakesOf, mistakeText } from './mistakes';
import { planPoses, PROBE_SIZE, probeNormalMap, type CheckMesh, type PosePlan } from './poses';
import type { Exercise } from './starters';

/** A step's solution is about 1 500 characters; a text twenty times that is not an answer. */
export const MAX_CHECK_CHARS = 30_000;
/** One pose is one draw of a small target: a few milliseconds even on a software GPU. */
export const POSE_BUDGET_MS = 2_000;
/** How long the check waits for a normal map still on its way. */
const MAP_WAIT_MS = 15_000;
/** Work between two turns of the page, ms. */
const SLICE_MS = 30;

export interface MistakeMatch {
  id: string;
  /** True when the student's pictures agree with the mistake's within the tolerance. */
  exact: boolean;
  /** How far the student's pictures are from the mistake's (compare.ts, `distance`). */
  distance: number;
}

/**
 * A mistake that does not match exactly is named only when the student's shader is at most this
 * fraction as far from it as from the solution: clearly nearer, not merely the least far of
 * several that all differ (a starter left as it is resembles none of them).
 */
export const NEARER = 0.5;

export type CheckResult =
  | { kind: 'refused'; length: number; limit: number }
  | { kind: 'compile-error'; error: ShaderCompileError }
  | { kind: 'context-lost' }
  | { kind: 'too-slow'; ms: number; limitMs: number }
  | { kind: 'unavailable'; reason: 'no-float-target' | 'maps-missing' }
  | {
      kind: 'compared';
      passed: boolean;
      comparison: Comparison;
      /** Uniforms the app sets that the student's shader does not declare. */
      missing: string[];
      /** How far the student's pictures are from the solution's (with 1 added when the uniforms differ). */
      distance: number;
      /** Whether the pictures alone agree (a shader can draw the right picture and still fail: `tex_image`). */
      picturesAgree: boolean;
      /** The tolerance the verdict used. */
      tolerance: Tolerance;
      mistake: MistakeMatch | null;
      heat: HeatImage;
      plan: PosePlan;
      /** The check's wall-clock time, ms. */
      ms: number;
      /** Shaders drawn for it (the student's, the solution unless kept from before, the mistakes that stayed in the running). */
      sidesDrawn: number;
    };

export interface CheckRunnerOptions {
  renderer: Renderer;
  /** Asks for a normal map the check needs that is not made yet (the workbench's map set). */
  requestMap?: (format: NormalFormat) => void;
  /** The float targets' size (default CHECK_SIZE). */
  size?: number;
}

class Stop extends Error {
  constructor(readonly result: CheckResult) {
    super(result.kind);
  }
}

/** One shader's renders of every pose, and the uniforms its program lacks. */
interface Side {
  renders: Float32Array[];
  missing: string[];
}

/** Drawing stops early when `keepGoing` says no (a mistake that can no longer be the closest). */
type Watch = (pose: number, render: Float32Array) => boolean;

export class CheckRunner {
  /** Tests may shorten it to see the "too slow" answer without a slow shader. */
  poseBudgetMs = POSE_BUDGET_MS;
  private readonly renderer: Renderer;
  private readonly requestMap: (format: NormalFormat) => void;
  private readonly size: number | undefined;
  private readonly items: Readonly<Record<CheckMesh, readonly DrawItem[]>>;
  private readonly scratch = createDrawScratch();
  private readonly probe = probeNormalMap();
  /** The solution's renders for one step and one set of textures. */
  private kept: { exercise: Exercise; inputs: unknown[]; side: Side } | null = null;

  constructor(options: CheckRunnerOptions) {
    this.renderer = options.renderer;
    this.requestMap = options.requestMap ?? (() => {});
    this.size = options.size;
    const cube = lessonCube();
    this.items = {
      cube: [{ label: 'cube', geometry: cube, model: cubeModel('cube') }],
      'scaled-cube': [{ label: 'cube, non-uniform scale', geometry: cube, model: cubeModel('scaled-cube') }],
      mirrored: [{ label: 'mirrored UVs', geometry: mirroredQuads(), model: mat4.fromScaling(mat4.create(), [0.6, 0.6, 0.6]) }],
    };
  }

  async check(exercise: Exercise, text: string): Promise<CheckResult> {
    const started = performance.now();
    if (text.length > MAX_CHECK_CHARS) return { kind: 'refused', length: text.length, limit: MAX_CHECK_CHARS };
    const passes = this.passesOf(exercise);
    const probes = passes.flatMap((pass, i) => (pass.defines.Z_FROM_XY ? [i] : []));
    const plan = planPoses(exercise.kind, { maps: passes.length, probes, size: this.size });
    const file = exercise.step.file;
    try {
      await this.mapsReady(passes);
      let sidesDrawn = 1;
      const student = await this.side(plan, passes, { name: file, source: text });
      const inputs = this.inputsOf(passes);
      let solution: Side;
      if (
        this.kept &&
        this.kept.exercise === exercise &&
        sameInputs(this.kept.inputs, inputs) &&
        this.kept.side.renders[0]?.length === plan.width * plan.height * 4
      ) {
        solution = this.kept.side;
      } else {
        solution = await this.side(plan, passes, { name: file, source: exercise.solution }, { trusted: true });
        this.kept = { exercise, inputs, side: solution };
        sidesDrawn++;
      }
      const comparison = compareRenders(plan, solution.renders, student.renders, AMBIENT);
      const interfaceDiffers = !sameNames(student.missing, solution.missing);
      const passed = agrees(comparison) && !interfaceDiffers;
      let mistake: MistakeMatch | null = null;
      if (!passed) {
        const own = distance(comparison) + (interfaceDiffers ? 1 : 0);
        let best: MistakeMatch | null = null;
        for (const known of mistakesOf(exercise.step.id)) {
          // Differing pixels only add up: once this mistake's colour share alone passes the best so
          // far (or the solution's), it cannot be the closest, and the rest of it is not drawn. (No
          // mistake discards pixels, so it covers what the solution covers: the same denominator.)
          const bar = Math.min(best?.distance ?? Infinity, own);
          let differing = 0;
          const watch: Watch = (p, render) => {
            differing += countDiffering(student.renders[p], render);
            return differing / comparison.pixels < bar;
          };
          const side = await this.side(
            plan,
            passes,
            { name: file, source: mistakeText(exercise.solution, known) },
            { trusted: true, watch },
          );
          sidesDrawn++;
          if (side.renders.length < plan.poses.length) continue;
          const against = compareRenders(plan, side.renders, student.renders, AMBIENT);
          const sameInterface = sameNames(side.missing, student.missing);
          const score = distance(against) + (sameInterface ? 0 : 1);
          if (!best || score < best.distance) best = { id: known.id, distance: score, exact: agrees(against) && sameInterface };
        }
        if (best && (best.exact ? best.distance < own : best.distance <= NEARER * own)) mistake = best;
      }
      return {
        kind: 'compared',
        passed,
        picturesAgree: agrees(comparison),
        tolerance: TOLERANCE,
        comparison,
        missing: student.missing,
        distance: passed ? 0 : distance(comparison) + (interfaceDiffers ? 1 : 0),
        mistake,
        heat: heatMap(comparison, plan),
        plan,
        ms: performance.now() - started,
        sidesDrawn,
      };
    } catch (error) {
      if (error instanceof Stop) return error.result;
      throw error;
    }
  }

  /** One pass per normal map the step shows, each over the whole target, with the step's effects. */
  private passesOf(exercise: Exercise): PlannedPass[] {
    const { maps } = exercise.step;
    const formats = [maps.left, ...(maps.right && maps.right !== maps.left ? [maps.right] : [])];
    const effects = { ...DEFAULT_EFFECTS, ...exercise.step.effects, mistake: false, normalMatrix: false, overlay: false };
    return formats.map((left) => {
      const [pass] = planPasses({ effects, maps: { left, right: null, divider: 0.5 } });
      return { ...pass, key: defineLines(pass.defines).join('\n') };
    });
  }

  /** What the renders are made from besides the shader: the colour texture and the normal maps (by identity). */
  private inputsOf(passes: readonly PlannedPass[]): unknown[] {
    return (
      this.renderer.offscreen.lend((_gpu, source) => [
        source.colour,
        ...passes.map((pass) => (pass.format && pass.reads.normalMap ? source.normalMap(pass.format) : null)),
      ]) ?? []
    );
  }

  /** Waits until the textures of every pass are there, asking for the ones that are not. */
  private async mapsReady(passes: readonly PlannedPass[]): Promise<void> {
    const deadline = performance.now() + MAP_WAIT_MS;
    for (;;) {
      const ready = this.renderer.offscreen.lend((gpu, source) => gpu.textures.forPasses(passes, source) !== null);
      if (ready === null) throw new Stop({ kind: 'context-lost' });
      if (ready) return;
      for (const pass of passes) if (pass.format) this.requestMap(pass.format);
      if (performance.now() > deadline) throw new Stop({ kind: 'unavailable', reason: 'maps-missing' });
      await new Promise((resolve) => setTimeout(resolve, 100));
    }
  }

  /**
   * Every pose drawn with `fragment`, each with the pass of its view's map. A reference
   * (`trusted`) that does not build is the lab's own fault, and says so. `watch` may stop the
   * drawing early (the renders then fall short of the plan's poses).
   */
  private async side(
    plan: PosePlan,
    passes: readonly PlannedPass[],
    fragment: { name: string; source: string },
    options: { trusted?: boolean; watch?: Watch } = {},
  ): Promise<Side> {
    const renders: Float32Array[] = [];
    const missing = new Set<string>();
    let slice = performance.now();
    for (let p = 0; p < plan.poses.length; p++) {
      const pass = passes[plan.views[plan.poses[p].view].map];
      const started = performance.now();
      const outcome = this.renderer.offscreen.lend((gpu, source) => {
        const lookup = gpu.programs.forCheck(pass, fragment);
        if (lookup.error) return lookup.error;
        const entry = lookup.entry!;
        for (const name of pass.uniforms) if (!entry.declared.has(name)) missing.add(name);
        return this.drawPose(gpu, source, plan, pass, entry, p);
      });
      if (outcome === null || outcome === 'lost') throw new Stop({ kind: 'context-lost' });
      if (outcome instanceof ShaderCompileError) {
        if (options.trusted) throw new Error(`The lab's own reference shader does not build: ${outcome.message}`);
        throw new Stop({ kind: 'compile-error', error: outcome });
      }
      if (outcome === 'no-float-target') throw new Stop({ kind: 'unavailable', reason: 'no-float-target' });
      const ms = performance.now() - started;
      if (ms >= this.poseBudgetMs) throw new Stop({ kind: 'too-slow', ms, limitMs: this.poseBudgetMs });
      renders.push(outcome);
      if (options.watch && !options.watch(p, outcome)) break;
      // Let the page draw and answer between slices of about two frames' worth of work.
      if (performance.now() - slice > SLICE_MS) {
        await new Promise((resolve) => setTimeout(resolve, 0));
        slice = performance.now();
      }
    }
    return { renders, missing: [...missing].sort() };
  }

  private drawPose(
    gpu: GpuResources,
    source: TextureSource,
    plan: PosePlan,
    pass: PlannedPass,
    entry: ProgramEntry,
    p: number,
  ): Float32Array | 'lost' | 'no-float-target' {
    const gl = gpu.gl;
    const pose = plan.poses[p];
    const view = plan.views[pose.view];
    const white = pose.albedo === 'white';
    // Over white, the colour texture is not bound: this pose binds its own on unit 0.
    const drawn: PlannedPass = white ? { ...pass, reads: { ...pass.reads, colour: false } } : pass;
    const own = gpu.textures.forPasses([drawn], source);
    if (!own) return 'lost'; // gone since mapsReady: only a new source does that
    const made: WebGLTexture[] = [];
    const texture = (width: number, texels: Uint8Array): WebGLTexture => {
      const t = gl.createTexture();
      made.push(t);
      gl.bindTexture(gl.TEXTURE_2D, t);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, width, 0, gl.RGBA, gl.UNSIGNED_BYTE, texels);
      // One level, sampled nearest: complete without mipmaps, and no texel averaged with another.
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      return t;
    };
    try {
      let textures: PassTextures[] = own;
      if (view.probe) {
        const probe: UploadedTexture = {
          texture: texture(PROBE_SIZE, this.probe),
          path: 'uncompressed',
          internalFormat: 'RGBA8',
          gpuBytes: PROBE_SIZE * PROBE_SIZE * 4,
        };
        textures = [{ normalMap: probe, errorImage: null }]; // drawPasses binds it on the normals' unit
      }
      const whiteTexture = white ? texture(1, new Uint8Array([255, 255, 255, 255])) : null;
      const target = {
        view: { ...view.camera, ...pose.light },
        shininess: DEFAULT_SHININESS,
        width: plan.width,
        height: plan.height,
        transparent: true,
      };
      const ready = {
        textures,
        items: this.items[view.mesh],
        lookups: [{ entry, error: null, fresh: false, fallback: false }],
        programs: [entry],
      };
      const data = readFloatTarget(gl, plan.width, plan.height, () => {
        // Bound here, after the target was made: making it binds its own texture on the active unit.
        if (whiteTexture) {
          gl.activeTexture(gl.TEXTURE0);
          gl.bindTexture(gl.TEXTURE_2D, whiteTexture);
        }
        drawPasses(gpu, [drawn], ready, target, this.scratch);
      });
      return gl.isContextLost() ? 'lost' : data;
    } catch (error) {
      if (gl.isContextLost()) return 'lost';
      if (error instanceof Error && /EXT_color_buffer_float/.test(error.message)) return 'no-float-target';
      throw error;
    } finally {
      for (const t of made) gl.deleteTexture(t);
    }
  }
}

/** Pixels of one pose whose colour differs beyond the tolerance (the early stop's running count). */
function countDiffering(a: Float32Array, b: Float32Array): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (!(a[i + 3] > 0) && !(b[i + 3] > 0)) continue;
    if (pixelDifference(a, b, i) > TOLERANCE.colour) n++;
  }
  return n;
}

function sameNames(a: readonly string[], b: readonly string[]): boolean {
  return a.length === b.length && a.every((name, i) => name === b[i]);
}

function sameInputs(a: readonly unknown[], b: readonly unknown[]): boolean {
  return a.length === b.length && a.every((value, i) => value === b[i]);
}
