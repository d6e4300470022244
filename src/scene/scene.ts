/**
 * A scene is data: what to draw and which effects it declares. The renderer turns it into GL
 * work and builds nothing the scene does not ask for: no shader code, texture or uniform for
 * an effect that is off.
 */

export interface Effects {
  /** N·L diffuse light (off: the colour texel alone). */
  diffuse: boolean;
  /** Perturb N with the normal map through TBN. */
  normalMap: boolean;
  /** Read the Z-stripped map and rebuild z from x and y (needs normalMap). */
  zFromXY: boolean;
  /** Declare the sampler as the course text does (`tex_image`), to show its slip. */
  courseSamplerName: boolean;
}

export type EffectName = keyof Effects;

export const EFFECT_NAMES: readonly EffectName[] = ['diffuse', 'normalMap', 'zFromXY', 'courseSamplerName'];

/** The #define each effect turns on in the shaders. */
export const EFFECT_DEFINES: Readonly<Record<EffectName, string>> = {
  diffuse: 'DIFFUSE',
  normalMap: 'NORMAL_MAP',
  zFromXY: 'Z_FROM_XY',
  courseSamplerName: 'COURSE_SAMPLER_NAME',
};

export interface View {
  /** Camera orbit around the cube, degrees. */
  yaw: number;
  pitch: number;
  /** Camera distance from the cube's centre, in cube half-sizes. */
  distance: number;
  /** Direction towards the light, degrees: around the vertical axis, and above the horizon. */
  lightAzimuth: number;
  lightElevation: number;
}

export interface Scene {
  mesh: 'cube';
  effects: Effects;
  view: View;
}

export const DEFAULT_EFFECTS: Readonly<Effects> = { diffuse: true, normalMap: true, zFromXY: false, courseSamplerName: false };

/** The course's "fixed camera": a three-quarter view that shows three faces. */
export const DEFAULT_VIEW: Readonly<View> = { yaw: -35, pitch: 25, distance: 6, lightAzimuth: -50, lightElevation: 35 };

export const VIEW_LIMITS: Readonly<Record<keyof View, readonly [number, number]>> = {
  yaw: [-180, 180],
  pitch: [-89, 89],
  distance: [2.5, 12],
  lightAzimuth: [-180, 180],
  lightElevation: [-89, 89],
};

export function defaultScene(): Scene {
  return { mesh: 'cube', effects: { ...DEFAULT_EFFECTS }, view: { ...DEFAULT_VIEW } };
}

/** Effects as they take part in drawing: z-from-xy means nothing without the normal map. */
export function activeEffects(effects: Effects): Effects {
  return { ...effects, zFromXY: effects.normalMap && effects.zFromXY };
}

/** One #define per active effect, and nothing else. */
export function definesFor(effects: Effects): Record<string, boolean> {
  const active = activeEffects(effects);
  return Object.fromEntries(EFFECT_NAMES.filter((name) => active[name]).map((name) => [EFFECT_DEFINES[name], true]));
}

/** The lesson's two normal maps: RGB in BC1, and Z-stripped (blue zeroed) in BC1. */
export type NormalMapName = 'bc1' | 'bc1-xy';

/** Which normal map the scene needs on the GPU, if any. */
export function normalMapFor(effects: Effects): NormalMapName | null {
  const active = activeEffects(effects);
  if (!active.normalMap) return null;
  return active.zFromXY ? 'bc1-xy' : 'bc1';
}

/** The uniforms the app sets for these effects: what the linked program must declare. */
export function uniformsFor(effects: Effects): string[] {
  const active = activeEffects(effects);
  return [
    'u_model',
    'u_viewProjection',
    'tex_diffuse', // the app always sets this name; COURSE_SAMPLER_NAME shows what happens when the shader says otherwise
    ...(active.normalMap ? ['tex_normals'] : []),
    ...(active.diffuse ? ['u_lightDirection', 'u_ambient'] : []),
  ];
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
