/**
 * A scene plans only the passes and defines its effects declare (the split view, each format's
 * layout of x and y), and the view round-trips through the URL, garbage and absurd values refused.
 */
import { describe, expect, it } from 'vitest';
import { clampView, DEFAULT_EFFECTS, DEFAULT_MAPS, DEFAULT_VIEW, planPasses, type Effects, type MapChoice } from '../../../src/scene/scene';
import type { NormalFormat } from '../../../src/texture/normal-codec';
import { formatViewQuery, parseViewQuery } from '../../../src/ui/url-state';
import { say } from '../../../src/i18n/phrase';

const effects = (change: Partial<Effects>): Effects => ({ ...DEFAULT_EFFECTS, ...change });
const scene = (fx: Partial<Effects>, maps: Partial<MapChoice> = {}) => ({ effects: effects(fx), maps: { ...DEFAULT_MAPS, ...maps } });

describe('a scene simulates only the effects it declares', () => {
  it('plans the split view as two strips, DXT1 left and Z-stripped DXT1 right, one #define per effect', () => {
    const [left, right] = planPasses(scene({}));
    expect([left.from, left.to, right.from, right.to]).toEqual([0, 0.5, 0.5, 1]);
    expect(left.defines).toEqual({ DIFFUSE: true, NORMAL_MAP: true });
    expect(right.defines).toEqual({ DIFFUSE: true, NORMAL_MAP: true, Z_FROM_XY: true });
    expect([left.format, right.format]).toEqual(['bc1', 'bc1-xy']);
  });

  it('reads each format the way it stores x and y', () => {
    const define = (format: NormalFormat) => planPasses(scene({}, { left: format, right: null }))[0].defines;
    expect(define('bc3n')).toMatchObject({ NORMAL_XY_AG: true });
    expect(define('bc5')).toMatchObject({ Z_FROM_XY: true });
    expect(define('astc')).toEqual({ DIFFUSE: true, NORMAL_MAP: true, NORMAL_XY_RA: true });
    expect(define('bc7')).toEqual({ DIFFUSE: true, NORMAL_MAP: true });
    expect(define('rgba8')).toEqual({ DIFFUSE: true, NORMAL_MAP: true });
  });

  it('one pass when nothing differs between the sides: no normal map, no right map, or the same map twice', () => {
    expect(planPasses(scene({ normalMap: false }))).toHaveLength(1);
    expect(planPasses(scene({}, { right: null }))).toHaveLength(1);
    expect(planPasses(scene({}, { right: 'bc1' }))).toHaveLength(1);
  });

  it('without the normal map: no map texture, no tex_normals, no map defines', () => {
    const [pass] = planPasses(scene({ normalMap: false }));
    expect(pass.defines).toEqual({ DIFFUSE: true });
    expect(pass.format).toBeNull();
    expect(pass.reads).toEqual({ colour: true, normalMap: false, errorImage: false });
    expect(pass.uniforms).not.toContain('tex_normals');
  });

  it('the error view reads only the error picture, and means nothing without a normal map', () => {
    const [pass] = planPasses(scene({ errorView: true }));
    expect(pass.defines).toEqual({ ERROR_VIEW: true });
    expect(pass.reads).toEqual({ colour: false, normalMap: false, errorImage: true });
    expect(pass.uniforms).toEqual(['u_model', 'u_viewProjection', 'tex_error']);
    expect(planPasses(scene({ errorView: true, normalMap: false }))[0].defines).not.toHaveProperty('ERROR_VIEW');
  });

  it('sets the light uniforms only when there is diffuse light', () => {
    expect(planPasses(scene({}))[0].uniforms).toEqual(
      expect.arrayContaining(['tex_diffuse', 'tex_normals', 'u_lightDirection', 'u_ambient']),
    );
    expect(planPasses(scene({ diffuse: false }))[0].uniforms).not.toContain('u_lightDirection');
  });

  it('specular anti-aliasing compiles in only with the highlight on: Toksvig reads the kept length, the geometric method reads nothing', () => {
    const [toksvig] = planPasses(scene({ specular: true, toksvig: true }, { right: null }));
    expect(toksvig.defines).toEqual({ DIFFUSE: true, SPECULAR: true, TOKSVIG: true, NORMAL_MAP: true });
    expect(toksvig.uniforms).toContain('tex_normalLength');
    expect(toksvig.reads).toEqual({ colour: true, normalMap: true, errorImage: false, normalLength: true });
    const [geometric] = planPasses(scene({ specular: true, geometricAA: true }, { right: null }));
    expect(geometric.defines).toEqual({ DIFFUSE: true, SPECULAR: true, GEOMETRIC_AA: true, NORMAL_MAP: true });
    expect(geometric.reads).toEqual({ colour: true, normalMap: true, errorImage: false });
    // Without the highlight, or (Toksvig) without a map whose levels kept a length: nothing at all.
    for (const fx of [
      { toksvig: true, geometricAA: true },
      { specular: true, toksvig: true, normalMap: false },
    ]) {
      const [pass] = planPasses(scene(fx, { right: null }));
      expect(pass.defines).not.toHaveProperty('TOKSVIG');
      expect(pass.uniforms).not.toContain('tex_normalLength');
      expect(pass.reads).not.toHaveProperty('normalLength');
    }
    expect(planPasses(scene({ toksvig: true, geometricAA: true }, { right: null }))[0].defines).not.toHaveProperty('GEOMETRIC_AA');
  });

  it('keeps the divider inside the canvas', () => {
    expect(planPasses(scene({}, { divider: 2 }))[0].to).toBe(0.95);
  });
});

describe('the view in the URL', () => {
  it('round-trips a view and effects through the query', () => {
    const state = {
      view: { yaw: 12.5, pitch: -10, distance: 7, lightAzimuth: 90, lightElevation: 10 },
      effects: effects({ errorView: true, diffuse: false }),
      maps: { left: 'bc5' as const, right: null, divider: 0.3 },
    };
    const query = formatViewQuery(state);
    expect(query).toContain('fx=normalMap,errorView');
    expect(query).toContain('right=none');
    const back = parseViewQuery(query);
    expect(back.problems).toEqual([]);
    expect(back.view).toEqual(state.view);
    expect(back.effects).toEqual(state.effects);
    expect(back.maps).toEqual(state.maps);
  });

  it('writes nothing for the default state', () => {
    expect(formatViewQuery({ view: { ...DEFAULT_VIEW }, effects: { ...DEFAULT_EFFECTS }, maps: { ...DEFAULT_MAPS } })).toBe('');
  });

  it('ignores garbage with a note, and clamps what is out of range', () => {
    const parsed = parseViewQuery('?yaw=abc&pitch=1e9&dist=-5&fx=normalMap,<script>&laz=540&left=bc9&split=x');
    expect(parsed.view.yaw).toBe(DEFAULT_VIEW.yaw);
    expect(parsed.view.pitch).toBe(89);
    expect(parsed.view.distance).toBe(2.5);
    expect(parsed.view.lightAzimuth).toBe(180);
    expect(parsed.effects).toEqual(effects({ diffuse: false, normalMap: true }));
    expect(parsed.maps).toEqual(DEFAULT_MAPS);
    expect(parsed.problems).toHaveLength(4);
    expect(parsed.problems.map((problem) => say(problem, 'en')).join(' ')).not.toContain('<script>');
  });

  it('refuses an absurdly long query and keeps the defaults', () => {
    const parsed = parseViewQuery(`?yaw=${'9'.repeat(5000)}`);
    expect(parsed.view).toEqual(DEFAULT_VIEW);
    expect(parsed.problems).toHaveLength(1);
  });

  it('clampView turns non-finite values into defaults and wraps angles', () => {
    expect(clampView({ ...DEFAULT_VIEW, yaw: NaN, lightAzimuth: -190 })).toMatchObject({ yaw: DEFAULT_VIEW.yaw, lightAzimuth: 170 });
  });
});
