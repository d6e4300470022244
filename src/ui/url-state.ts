/**
 * The view's state in the URL query, so a teacher can link to exactly what the class should see:
 *   ?yaw=-35&pitch=25&dist=6&laz=-50&lel=35&fx=diffuse,normalMap&left=bc1&right=bc1-xy&split=0.5
 * Only values that differ from the defaults are written. The query is untrusted: every value is
 * parsed as a number or a known effect name, clamped, and anything else is dropped with a note.
 */
import { clampShininess, clampView, DEFAULT_EFFECTS, DEFAULT_SHININESS, DEFAULT_MAPS, DEFAULT_VIEW, DIVIDER_LIMITS, EFFECT_NAMES, type Effects, type EffectName, type MapChoice, type View } from '../scene/scene';
import { BUILT_IN_MAP_IDS, type BuiltInMapId } from '../assets/manifest';
import { MESH_NAMES, type MeshName } from '../scene/meshes';
import { NORMAL_FORMAT_NAMES, type NormalFormat } from '../texture/normal-formats';

const VIEW_PARAMS: ReadonlyArray<readonly [keyof View, string]> = [
  ['yaw', 'yaw'],
  ['pitch', 'pitch'],
  ['distance', 'dist'],
  ['lightAzimuth', 'laz'],
  ['lightElevation', 'lel'],
];

export interface ViewState {
  view: View;
  effects: Effects;
  maps: MapChoice;
}

export interface ParsedViewState extends ViewState {
  /** What was ignored, in words, for the page to show. */
  problems: string[];
  /** Whether the link said anything about the effects or the maps (else a step's own apply). */
  given: { effects: boolean; maps: boolean };
  mesh: MeshName;
  /** The built-in normal map the link names (default: the wavy one). */
  map: BuiltInMapId;
  /** The specular exponent the link names (default DEFAULT_SHININESS). */
  shininess: number;
  /** The lesson step and language the link asks for, if any (checked by the caller). */
  step: string | null;
  language: string | null;
}

const MAX_QUERY_LENGTH = 2000;

export function parseViewQuery(search: string): ParsedViewState {
  const view = { ...DEFAULT_VIEW };
  const effects = { ...DEFAULT_EFFECTS };
  const maps = { ...DEFAULT_MAPS };
  const problems: string[] = [];
  if (search.length > MAX_QUERY_LENGTH) {
    return {
      view, effects, maps, mesh: 'cube', map: 'wavy', shininess: DEFAULT_SHININESS, step: null, language: null, given: { effects: false, maps: false },
      problems: ['The link’s settings are too long to be real; the default view is shown.'],
    };
  }
  const params = new URLSearchParams(search);
  for (const [key, param] of VIEW_PARAMS) {
    const raw = params.get(param);
    if (raw === null) continue;
    const value = raw.trim() === '' ? NaN : Number(raw);
    if (Number.isFinite(value)) view[key] = value;
    else problems.push(`Ignored ${param}: not a number.`);
  }
  const fx = params.get('fx');
  if (fx !== null) {
    for (const name of EFFECT_NAMES) effects[name] = false;
    for (const name of fx.split(',').map((s) => s.trim()).filter(Boolean)) {
      if ((EFFECT_NAMES as readonly string[]).includes(name)) effects[name as EffectName] = true;
      else problems.push('Ignored an unknown effect name in fx.');
    }
  }
  const isFormat = (value: string): value is NormalFormat => (NORMAL_FORMAT_NAMES as readonly string[]).includes(value);
  const left = params.get('left');
  if (left !== null) {
    if (isFormat(left)) maps.left = left;
    else problems.push('Ignored left: not a normal-map format.');
  }
  const right = params.get('right');
  if (right !== null) {
    if (right === 'none') maps.right = null;
    else if (isFormat(right)) maps.right = right;
    else problems.push('Ignored right: not a normal-map format.');
  }
  const split = params.get('split');
  if (split !== null) {
    const value = Number(split);
    if (split.trim() !== '' && Number.isFinite(value)) maps.divider = Math.min(DIVIDER_LIMITS[1], Math.max(DIVIDER_LIMITS[0], value));
    else problems.push('Ignored split: not a number.');
  }
  const given = { effects: fx !== null, maps: left !== null || right !== null || split !== null };
  const meshParam = params.get('mesh');
  let mesh: MeshName = 'cube';
  if (meshParam !== null) {
    if ((MESH_NAMES as readonly string[]).includes(meshParam)) mesh = meshParam as MeshName;
    else problems.push('Ignored mesh: not a mesh of the lab.');
  }
  const mapParam = params.get('map');
  let map: BuiltInMapId = 'wavy';
  if (mapParam !== null) {
    if ((BUILT_IN_MAP_IDS as readonly string[]).includes(mapParam)) map = mapParam as BuiltInMapId;
    else problems.push('Ignored map: not a built-in normal map.');
  }
  const shinParam = params.get('shin');
  let shininess = DEFAULT_SHININESS;
  if (shinParam !== null) {
    const value = shinParam.trim() === '' ? NaN : Number(shinParam);
    if (Number.isFinite(value)) shininess = clampShininess(value);
    else problems.push('Ignored shin: not a number.');
  }
  return { view: clampView(view), effects, maps, mesh, map, shininess, problems, given, step: params.get('step'), language: params.get('lang') };
}

function formatNumber(value: number): string {
  return String(Math.round(value * 100) / 100);
}

/** The query for a state; `extra` (the lesson's step and language) goes first. */
export function formatViewQuery(state: ViewState, extra: Readonly<Record<string, string>> = {}): string {
  const params = new URLSearchParams(extra);
  for (const [key, param] of VIEW_PARAMS) {
    if (formatNumber(state.view[key]) !== formatNumber(DEFAULT_VIEW[key])) params.set(param, formatNumber(state.view[key]));
  }
  if (EFFECT_NAMES.some((name) => state.effects[name] !== DEFAULT_EFFECTS[name])) {
    params.set('fx', EFFECT_NAMES.filter((name) => state.effects[name]).join(','));
  }
  if (state.maps.left !== DEFAULT_MAPS.left) params.set('left', state.maps.left);
  if (state.maps.right !== DEFAULT_MAPS.right) params.set('right', state.maps.right ?? 'none');
  if (formatNumber(state.maps.divider) !== formatNumber(DEFAULT_MAPS.divider)) params.set('split', formatNumber(state.maps.divider));
  const query = params.toString().replace(/%2C/g, ',');
  return query ? `?${query}` : '';
}

/** Everything a link carries: the view, effects and maps, and the mesh, the step and the language. */
export interface LinkState extends ViewState {
  mesh: MeshName;
  map: BuiltInMapId;
  shininess: number;
  /** The step's id; the default step is left out. */
  step: string;
  defaultStep: string;
  language: string;
  /** The exercise or the worked example (?mode=exercise); the worked example, the default, is left out. */
  mode?: string;
}

/** The whole query for the page's state: the one place the URL is written from. */
export function formatLink(state: LinkState): string {
  const extra: Record<string, string> = state.step === state.defaultStep ? {} : { step: state.step };
  if (state.mesh !== 'cube') extra.mesh = state.mesh;
  if (state.map !== 'wavy') extra.map = state.map;
  if (Math.round(state.shininess) !== DEFAULT_SHININESS) extra.shin = String(Math.round(state.shininess));
  extra.lang = state.language;
  if (state.mode && state.mode !== 'solution') extra.mode = state.mode;
  return formatViewQuery(state, extra);
}
