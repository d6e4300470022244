import { describe, expect, it } from 'vitest';
import { clampView, DEFAULT_EFFECTS, DEFAULT_VIEW, definesFor, normalMapFor, uniformsFor, type Effects } from '../../src/scene/scene';
import { formatViewQuery, parseViewQuery } from '../../src/ui/url-state';

const effects = (change: Partial<Effects>): Effects => ({ ...DEFAULT_EFFECTS, ...change });

describe('a scene simulates only the effects it declares', () => {
  it('emits one #define per active effect and nothing else', () => {
    expect(definesFor(effects({}))).toEqual({ DIFFUSE: true, NORMAL_MAP: true });
    expect(definesFor(effects({ diffuse: false, normalMap: false }))).toEqual({});
    expect(definesFor(effects({ zFromXY: true }))).toEqual({ DIFFUSE: true, NORMAL_MAP: true, Z_FROM_XY: true });
  });

  it('drops z-from-xy without the normal map, in defines, textures and uniforms alike', () => {
    const off = effects({ normalMap: false, zFromXY: true });
    expect(definesFor(off)).toEqual({ DIFFUSE: true });
    expect(normalMapFor(off)).toBeNull();
    expect(uniformsFor(off)).not.toContain('tex_normals');
  });

  it('asks for the texture the effects read: none, the RGB map or the Z-stripped map', () => {
    expect(normalMapFor(effects({}))).toBe('bc1');
    expect(normalMapFor(effects({ zFromXY: true }))).toBe('bc1-xy');
    expect(normalMapFor(effects({ normalMap: false }))).toBeNull();
  });

  it('sets the light uniforms only when there is diffuse light', () => {
    expect(uniformsFor(effects({}))).toEqual(expect.arrayContaining(['tex_diffuse', 'tex_normals', 'u_lightDirection', 'u_ambient']));
    expect(uniformsFor(effects({ diffuse: false }))).not.toContain('u_lightDirection');
  });
});

describe('the view in the URL', () => {
  it('round-trips a view and effects through the query', () => {
    const state = { view: { yaw: 12.5, pitch: -10, distance: 7, lightAzimuth: 90, lightElevation: 10 }, effects: effects({ zFromXY: true, diffuse: false }) };
    const query = formatViewQuery(state);
    expect(query).toContain('fx=normalMap,zFromXY');
    const back = parseViewQuery(query);
    expect(back.problems).toEqual([]);
    expect(back.view).toEqual(state.view);
    expect(back.effects).toEqual(state.effects);
  });

  it('writes nothing for the default state', () => {
    expect(formatViewQuery({ view: { ...DEFAULT_VIEW }, effects: { ...DEFAULT_EFFECTS } })).toBe('');
  });

  it('ignores garbage with a note, and clamps what is out of range', () => {
    const parsed = parseViewQuery('?yaw=abc&pitch=1e9&dist=-5&fx=normalMap,<script>&laz=540');
    expect(parsed.view.yaw).toBe(DEFAULT_VIEW.yaw);
    expect(parsed.view.pitch).toBe(89);
    expect(parsed.view.distance).toBe(2.5);
    expect(parsed.view.lightAzimuth).toBe(180);
    expect(parsed.effects).toEqual(effects({ diffuse: false, normalMap: true }));
    expect(parsed.problems).toHaveLength(2);
    expect(parsed.problems.join(' ')).not.toContain('<script>');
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
