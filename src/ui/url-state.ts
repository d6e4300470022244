/**
 * The view's state in the URL query, so a teacher can link to exactly what the class should see:
 *   ?yaw=-35&pitch=25&dist=4.6&laz=-50&lel=35&fx=diffuse,normalMap
 * Only values that differ from the defaults are written. The query is untrusted: every value is
 * parsed as a number or a known effect name, clamped, and anything else is dropped with a note.
 */
import { clampView, DEFAULT_EFFECTS, DEFAULT_VIEW, EFFECT_NAMES, type Effects, type EffectName, type View } from '../scene/scene';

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
}

export interface ParsedViewState extends ViewState {
  /** What was ignored, in words, for the page to show. */
  problems: string[];
}

const MAX_QUERY_LENGTH = 2000;

export function parseViewQuery(search: string): ParsedViewState {
  const view = { ...DEFAULT_VIEW };
  const effects = { ...DEFAULT_EFFECTS };
  const problems: string[] = [];
  if (search.length > MAX_QUERY_LENGTH) {
    return { view, effects, problems: ['The link’s settings are too long to be real; the default view is shown.'] };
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
  return { view: clampView(view), effects, problems };
}

function formatNumber(value: number): string {
  return String(Math.round(value * 100) / 100);
}

export function formatViewQuery(state: ViewState): string {
  const params = new URLSearchParams();
  for (const [key, param] of VIEW_PARAMS) {
    if (formatNumber(state.view[key]) !== formatNumber(DEFAULT_VIEW[key])) params.set(param, formatNumber(state.view[key]));
  }
  if (EFFECT_NAMES.some((name) => state.effects[name] !== DEFAULT_EFFECTS[name])) {
    params.set('fx', EFFECT_NAMES.filter((name) => state.effects[name]).join(','));
  }
  const query = params.toString().replace(/%2C/g, ',');
  return query ? `?${query}` : '';
}
