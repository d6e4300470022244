/**
 * A scene is data: what to draw and which effects it declares. The renderer turns it into GL
 * work and builds nothing the scene does not ask for: no shader code, texture or uniform for
 * an effect that is off.
 */

import type { BuiltInMapId } from '../assets/manifest';
import type { DeviceProfile } from '../devices/device-profiles';
import { NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats/registry';
import type { MeshName, TangentSource } from '../mesh/scene-meshes';
import { debugDefine, type DebugChannel } from './debug-channels';
import { DEFAULT_LEVELS, sameLevel, withLevel, type LevelChoice, type LevelSides } from './levels';

export interface Effects {
  /** N·L diffuse light (off: the colour texel alone). */
  diffuse: boolean;
  /** Perturb N with the normal map through TBN. */
  normalMap: boolean;
  /** Show each side's per-texel angular error as a colour ramp instead of the lit cube. */
  errorView: boolean;
  /** Declare the sampler as the course text does (`tex_image`), to show its slip. */
  courseSamplerName: boolean;
  /** A lesson step's "show me the mistake": the SHOW_MISTAKE define. */
  mistake: boolean;
  /** Normals through the inverse transpose (off: the lesson's mat3(model)). */
  normalMatrix: boolean;
  /** Draw the tangent frames over the mesh. */
  overlay: boolean;
  /** A Blinn–Phong highlight on top of the diffuse light: normal-map errors show in highlights far more than in diffuse light. */
  specular: boolean;
  /** Lighting only: the colour texture replaced by a neutral grey, so only the normals vary. */
  lightingOnly: boolean;
  /**
   * Each side's picture against the same picture drawn with the uncompressed map, as
   * |difference| × `differenceScale` (planDifference; drawn by src/scene/difference-view.ts).
   */
  differenceView: boolean;
  /**
   * The lesson's B = cross(N, T), the tangent's handedness w ignored: right on the cube, an
   * inverted picture wherever a model's UVs are mirrored (the seam it makes is the lesson).
   */
  ignoreHandedness: boolean;
  /** With the highlight on: Toksvig's specular anti-aliasing, the exponent lowered where a mip level averaged the normals short. */
  toksvig: boolean;
  /** With the highlight on: geometric specular anti-aliasing, the exponent lowered by how much N changes across the pixel. */
  geometricAA: boolean;
}

export type EffectName = keyof Effects;

/** Which normal map each side of the split view reads; `right: null` means no split. */
export interface MapChoice {
  left: NormalFormat;
  right: NormalFormat | null;
  /** Where the divider sits, as a fraction of the canvas width. */
  divider: number;
}

export interface View {
  /** Camera orbit around the cube, degrees. */
  yaw: number;
  pitch: number;
  /** Camera distance from the cube's centre, in cube half-sizes: far enough for the cube to cover a few dozen pixels. */
  distance: number;
  /** Direction towards the light, degrees: around the vertical axis, and above the horizon. */
  lightAzimuth: number;
  lightElevation: number;
}

export interface OverlayOptions {
  /** At each vertex, or at each triangle's centre. */
  at: 'vertices' | 'faces';
  /** Segment length, world units. */
  length: number;
  /** Drawn over everything (off: hidden behind the surface, like any geometry). */
  onTop: boolean;
}

/** Where each side's tangents come from (src/mesh/scene-meshes.ts): two methods side by side split the view as two maps do. */
export interface TangentChoice {
  left: TangentSource;
  right: TangentSource;
}

export const DEFAULT_TANGENTS: Readonly<TangentChoice> = { left: 'own', right: 'own' };

export { DEBUG_CHANNELS, debugDefine, isDebugChannel, type DebugChannel } from './debug-channels';

export interface Scene {
  mesh: MeshName;
  tangents: TangentChoice;
  /** The material's normalTexture.scale (a brought model's; 1 otherwise): the map's x and y are multiplied by it. */
  normalScale?: number;
  /** Which built-in normal map (and its colour texture) the lesson shows; a map someone brings replaces it until another is chosen. */
  map: BuiltInMapId;
  effects: Effects;
  view: View;
  maps: MapChoice;
  overlay: OverlayOptions;
  /** The specular highlight's exponent (used while the specular effect is on). */
  shininess: number;
  /** The difference view's k: a difference of d levels shows as min(255, k·d) (used while that view is on). */
  differenceScale: DifferenceScale;
  /** An accuracy variant's defines (src/measure/variants.ts), to show it on the cube; usually none. */
  variant?: Readonly<Record<string, boolean>>;
  /**
   * The device the lesson's GL context stands in for (src/devices/device-profiles.ts): the
   * compression extensions it lacks are hidden, so its maps are sampled as there. None: this browser.
   */
  device?: DeviceProfile;
  /** A debug channel drawn instead of the lit picture, by the lab's own shader (src/scene/frame.ts, `fragmentOf`); null: the picture. */
  debug: DebugChannel | null;
  /** The mip level each side samples (src/scene/levels.ts); absent: the GPU's choice on both. */
  level?: LevelSides;
  /** Anisotropic filtering of the normal map, its degree (1 or absent: off); only where the context has EXT_texture_filter_anisotropic. */
  anisotropy?: number;
}

export const DEFAULT_OVERLAY: Readonly<OverlayOptions> = { at: 'vertices', length: 0.35, onTop: false };

export const DEFAULT_EFFECTS: Readonly<Effects> = {
  diffuse: true,
  normalMap: true,
  errorView: false,
  courseSamplerName: false,
  mistake: false,
  normalMatrix: false,
  overlay: false,
  specular: false,
  lightingOnly: false,
  differenceView: false,
  ignoreHandedness: false,
  toksvig: false,
  geometricAA: false,
};

/** Every effect, in the order of Effects (the order a link's `fx` lists them in). */
export const EFFECT_NAMES = Object.keys(DEFAULT_EFFECTS) as readonly EffectName[];

/** The Blinn–Phong exponent: from a broad sheen to a pin-point highlight. */
export const SHININESS_LIMITS = [4, 512] as const;
export const DEFAULT_SHININESS = 32;

/** A shininess inside SHININESS_LIMITS; anything not finite → the default. */
export function clampShininess(value: number): number {
  if (!Number.isFinite(value)) return DEFAULT_SHININESS;
  return Math.min(SHININESS_LIMITS[1], Math.max(SHININESS_LIMITS[0], value));
}

/** The difference view's choices of k: 4× shows only gross changes, 64× a change of 4 levels at full scale. */
export const DIFFERENCE_SCALES = [4, 16, 64] as const;
export type DifferenceScale = (typeof DIFFERENCE_SCALES)[number];
export const DEFAULT_DIFFERENCE_SCALE: DifferenceScale = 16;

/** A k from a number someone typed (a link): one of DIFFERENCE_SCALES, or null. */
export function differenceScaleOf(value: number): DifferenceScale | null {
  return (DIFFERENCE_SCALES as readonly number[]).includes(value) ? (value as DifferenceScale) : null;
}

/** The lesson's extra objective, side by side: DXT1 on the left, Z-stripped DXT1 on the right. */
export const DEFAULT_MAPS: Readonly<MapChoice> = { left: 'bc1', right: 'bc1-xy', divider: 0.5 };
export const DIVIDER_LIMITS = [0.05, 0.95] as const;

/** The course's "fixed camera": a three-quarter view that shows three faces. */
export const DEFAULT_VIEW: Readonly<View> = { yaw: -35, pitch: 25, distance: 6, lightAzimuth: -50, lightElevation: 35 };

export const VIEW_LIMITS: Readonly<Record<keyof View, readonly [number, number]>> = {
  yaw: [-180, 180],
  pitch: [-89, 89],
  distance: [2.5, 80],
  lightAzimuth: [-180, 180],
  lightElevation: [-89, 89],
};

export function defaultScene(): Scene {
  return {
    mesh: 'cube',
    tangents: { ...DEFAULT_TANGENTS },
    map: 'wavy',
    effects: { ...DEFAULT_EFFECTS },
    view: { ...DEFAULT_VIEW },
    maps: { ...DEFAULT_MAPS },
    overlay: { ...DEFAULT_OVERLAY },
    shininess: DEFAULT_SHININESS,
    differenceScale: DEFAULT_DIFFERENCE_SCALE,
    debug: null,
  };
}

/**
 * One draw of the cube into a vertical strip of the canvas, with everything it needs: the
 * renderer builds exactly these programs and textures, and sets exactly these uniforms.
 */
export interface Pass {
  /** The strip, as fractions of the canvas width: [from, to). */
  from: number;
  to: number;
  /** The normal map this pass reads or shows the error of; null when it reads none. */
  format: NormalFormat | null;
  /** Whose tangents this pass draws the mesh with (and the overlay shows). */
  tangents: TangentSource;
  /** `normalLength`: the kept length of the map's levels (TOKSVIG, src/texture/normals/length-map.ts); absent: not read. */
  reads: { colour: boolean; normalMap: boolean; errorImage: boolean; normalLength?: boolean };
  /** One #define per effect the pass simulates, and nothing else. */
  defines: Record<string, boolean>;
  /** The uniforms the app sets for this pass: what its program must declare. */
  uniforms: string[];
  /** A forced level or bias (FORCE_LEVEL, LOD_BIAS) where the pass reads the map; absent: the GPU's choice. */
  level?: LevelChoice;
}

/** One side of the plan: its strip, its map, whose tangents it draws, the material's normal scale, a debug channel or none. */
interface Side {
  format: NormalFormat;
  tangents: TangentSource;
  from: number;
  to: number;
  normalScale: number;
  debug: DebugChannel | null;
}

function passFor(effects: Effects, side: Side): Pass {
  const { format, tangents, from, to, normalScale, debug } = side;
  // A debug channel: the lit pass's strip, the channel's own reads.
  if (debug) return debugPass(passFor(effects, { ...side, debug: null }), debug, effects, format, normalScale);
  const normalMap = effects.normalMap;
  const errorView = normalMap && effects.errorView; // the error of a map nobody reads means nothing
  const layoutDefine = NORMAL_FORMATS[format].define;
  const defines: Record<string, boolean> = {};
  const uniforms = ['u_model', 'u_viewProjection'];
  if (effects.normalMatrix) {
    defines.NORMAL_MATRIX = true;
    uniforms.push('u_normalMatrix');
  }
  if (errorView) {
    defines.ERROR_VIEW = true;
    uniforms.push('tex_error');
  } else {
    if (effects.diffuse) {
      defines.DIFFUSE = true;
      uniforms.push('u_lightDirection', 'u_ambient');
      if (effects.specular) {
        defines.SPECULAR = true;
        uniforms.push('u_cameraPosition', 'u_shininess');
        if (effects.toksvig && normalMap) {
          defines.TOKSVIG = true;
          uniforms.push('tex_normalLength');
        }
        if (effects.geometricAA) defines.GEOMETRIC_AA = true;
      }
    }
    if (normalMap) {
      defines.NORMAL_MAP = true;
      if (layoutDefine) defines[layoutDefine] = true;
      uniforms.push('tex_normals');
      if (effects.ignoreHandedness) defines.IGNORE_HANDEDNESS = true;
      if (normalScale !== 1) {
        defines.NORMAL_SCALE = true;
        uniforms.push('u_normalScale');
      }
    }
    if (effects.courseSamplerName) defines.COURSE_SAMPLER_NAME = true;
    if (effects.mistake) defines.SHOW_MISTAKE = true;
    if (effects.lightingOnly) defines.LIGHTING_ONLY = true;
    // The app always sets this name; COURSE_SAMPLER_NAME shows what happens when the shader says otherwise.
    else uniforms.push('tex_diffuse');
  }
  return {
    from,
    to,
    format: normalMap ? format : null,
    tangents,
    reads: {
      colour: !errorView && !effects.lightingOnly,
      normalMap: normalMap && !errorView,
      errorImage: errorView,
      ...(defines.TOKSVIG ? { normalLength: true } : {}),
    },
    defines,
    uniforms,
  };
}

/**
 * The passes a scene needs: two strips when the split view compares two maps that are read, or
 * two sources of tangents (the right side then reads the right map if one is chosen, else the
 * left's); otherwise one pass over the whole canvas.
 */
export function planPasses(scene: PlannedScene): Pass[] {
  const { effects, maps } = scene;
  const debug = scene.debug ?? null;
  const tangents = scene.tangents ?? DEFAULT_TANGENTS;
  const normalScale = scene.normalScale ?? 1;
  const levels = scene.level ?? DEFAULT_LEVELS;
  const withVariant = (pass: Pass, level: LevelChoice): Pass =>
    withLevel(scene.variant ? { ...pass, defines: { ...pass.defines, ...scene.variant } } : pass, level);
  // A debug channel that reads no map draws the same on both sides' maps (and at both sides' levels).
  const readsMap = debug ? debugReadsMap(debug, effects) : effects.normalMap;
  const twoMaps = readsMap && maps.right !== null && maps.right !== maps.left;
  if (!twoMaps && tangents.left === tangents.right && (!readsMap || sameLevel(levels.left, levels.right))) {
    return [withVariant(passFor(effects, { format: maps.left, tangents: tangents.left, from: 0, to: 1, normalScale, debug }), levels.left)];
  }
  const divider = Math.min(DIVIDER_LIMITS[1], Math.max(DIVIDER_LIMITS[0], maps.divider));
  const right = twoMaps ? maps.right! : maps.left;
  return [
    withVariant(passFor(effects, { format: maps.left, tangents: tangents.left, from: 0, to: divider, normalScale, debug }), levels.left),
    withVariant(passFor(effects, { format: right, tangents: tangents.right, from: divider, to: 1, normalScale, debug }), levels.right),
  ];
}

/** What the plan reads of a scene (the debug channel, tangents, normal scale and levels may be left out: none, own, 1, auto). */
export type PlannedScene = Pick<Scene, 'effects' | 'maps' | 'variant'> &
  Partial<Pick<Scene, 'debug' | 'tangents' | 'normalScale' | 'level'>>;

/** Whether a debug channel reads the normal map: the texel always, the shading normal and N·L when the normal map is on. */
function debugReadsMap(channel: DebugChannel, effects: Effects): boolean {
  return channel === 'texel' || (effects.normalMap && (channel === 'shading-normal' || channel === 'n-dot-l'));
}

/** The channels that read the geometry's normal N (the tangent and B are built against it). */
const DEBUG_READS_NORMAL: ReadonlySet<DebugChannel> = new Set(['geometry-normal', 'tangent', 'bitangent', 'shading-normal', 'n-dot-l']);

/**
 * A debug channel's pass in place of the lit one (`lit`: its strip, and what a later field of
 * the plan adds): DEBUG_VIEW and the channel's own define, DEBUG_<NAME>, and only what that
 * channel reads: the map (with its layout's define) for the texel, and for the shading normal
 * and N·L while the normal map is on; the light for N·L; never the colour texture.
 */
function debugPass(lit: Pass, channel: DebugChannel, effects: Effects, format: NormalFormat, normalScale: number): Pass {
  const defines: Record<string, boolean> = { DEBUG_VIEW: true, [debugDefine(channel)]: true };
  const uniforms = ['u_model', 'u_viewProjection'];
  if (effects.normalMatrix && DEBUG_READS_NORMAL.has(channel)) {
    defines.NORMAL_MATRIX = true;
    uniforms.push('u_normalMatrix');
  }
  const readsMap = debugReadsMap(channel, effects);
  if (readsMap) {
    if (channel !== 'texel') defines.NORMAL_MAP = true; // the texel alone is read, not applied
    const layoutDefine = NORMAL_FORMATS[format].define;
    if (layoutDefine) defines[layoutDefine] = true;
    uniforms.push('tex_normals');
  }
  if (channel === 'n-dot-l') uniforms.push('u_lightDirection');
  // The bitangent and the shading normal are the lit shader's: with its w ignored, with the material's scale.
  if (effects.ignoreHandedness && (channel === 'bitangent' || (readsMap && channel !== 'texel'))) defines.IGNORE_HANDEDNESS = true;
  if (normalScale !== 1 && readsMap && channel !== 'texel') {
    defines.NORMAL_SCALE = true;
    uniforms.push('u_normalScale');
  }
  return {
    ...lit,
    format: readsMap ? format : null,
    reads: { colour: false, normalMap: readsMap, errorImage: false },
    defines,
    uniforms,
  };
}

/** The map every side is compared with in the difference view: the uncompressed one. */
export const REFERENCE_FORMAT: NormalFormat = 'rgba8';

/**
 * The difference view's second frame: the same scene, every pass's effects and shader the same,
 * drawn with the uncompressed map over the whole canvas; null when the view is off, or means
 * nothing (no normal map read; the error view or a debug channel, which draw no shaded picture).
 *
 * What "difference" is here, and why: the shaded colour, as the screen shows it (8-bit sRGB),
 * not the decoded normal. The angular-error view beside it already shows each map's own error,
 * texel by texel and whatever the light; this view shows how much of that error reaches the
 * picture under this light, this shader and this highlight: turning the light, sharpening the
 * highlight or switching on "lighting only" changes it, which is the lesson of the highlight
 * (errors show in it far more than in diffuse light). It is also the measure the lesson quotes
 * (how many pixels change by 8 levels or more), and, being made from two frames of the same
 * shader, it works with every step's own shader and with the student's edits.
 */
export function planDifference(scene: PlannedScene): Pass[] | null {
  const { effects } = scene;
  // A debug channel is not a shaded picture either.
  if (!effects.differenceView || !effects.normalMap || effects.errorView || scene.debug) return null;
  // The same sides' tangents, each with the uncompressed map: only the maps' difference shows.
  return planPasses({ ...scene, maps: { left: REFERENCE_FORMAT, right: null, divider: scene.maps.divider } });
}

/** Angles wrapped to (−180, 180], the rest clamped to VIEW_LIMITS; anything not finite → default. */
export function clampView(view: View): View {
  const out = { ...DEFAULT_VIEW };
  for (const key of Object.keys(VIEW_LIMITS) as Array<keyof View>) {
    let value = Number.isFinite(view[key]) ? view[key] : DEFAULT_VIEW[key];
    if (key === 'yaw' || key === 'lightAzimuth') value = wrapDegrees(value);
    const [lo, hi] = VIEW_LIMITS[key];
    out[key] = Math.min(hi, Math.max(lo, value));
  }
  return out;
}

function wrapDegrees(value: number): number {
  const wrapped = ((((value + 180) % 360) + 360) % 360) - 180;
  return wrapped === -180 ? 180 : wrapped;
}
