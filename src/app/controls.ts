/**
 * The controls beside the cube, bound to the store both ways: each control writes its part of
 * the scene, and every change of the scene is shown back in every control (a link, a step or a
 * cost-panel point may change them too).
 */
import { BUILT_IN_MAPS, type BuiltInMapId } from '../assets/manifest';
import { language, onLanguage, t } from '../i18n/i18n';
import { clampShininess, DEFAULT_VIEW, EFFECT_NAMES, planDifference, type EffectName, type Scene, type View } from '../scene/scene';
import { ANISOTROPY_DEGREES, AUTO_LEVEL, DEFAULT_LEVELS, LEVEL_CHOICES, levelCode, levelOf } from '../scene/levels';
import { MESH_NAMES, TANGENT_SOURCES, type MeshName, type TangentSource } from '../mesh/scene-meshes';
import { DEVICE_PROFILES, extensionOf, samples, type DeviceProfile } from '../devices/device-profiles';
import { NORMAL_FORMAT_NAMES, NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats/registry';
import { say, type Phrase } from '../i18n/phrase';
import { loadTexts } from '../i18n/table';
import { byId } from '../ui/dom';
import { formatLabel } from '../ui/messages';
import { attachDebugControls } from '../ui/debug-legend';
import { attachDifferenceControls } from '../ui/difference-legend';
import { attachOrbit } from '../ui/orbit';
import { attachDivider } from '../ui/split-view';
import type { Store } from './store';

export interface ControlsOptions {
  /** The tangent sources the mesh has ('own' always; a brought model's methods). */
  tangentSources(mesh: MeshName): readonly TangentSource[];
  /** The brought model's normalTexture.scale (undefined: none, or 1). */
  modelNormalScale(): number | undefined;
  /** The most anisotropic filtering the context allows (0: none). */
  maxAnisotropy(): number;
  /**
   * The text on the page: the mip-level menus and the two specular anti-aliasing effects are
   * offered only where it has their code (the Free lab's shader; no lesson step's), and turned
   * off where it has not.
   */
  shader: PageShader | null;
  /**
   * What a format's slot holds when it is not the format itself (a brought Basis file measured in
   * ASTC's place): the formats menus say that instead of the format's name.
   */
  formatName?(format: NormalFormat): Phrase | undefined;
  /** How many mip levels the map in a format's slot has, where known: the levels past it are not offered. */
  levelCount?(format: NormalFormat): number | undefined;
}

/** The fragment shader on the page (the renderer's shader session): it says 'change' when another text draws. */
export interface PageShader extends EventTarget {
  readonly fragment: { readonly source: string };
}

/** The choice of a brought model's tangents, side by side: only where the mesh has them (a model). */
function bindTangentSelects(store: Store, options: ControlsOptions): () => void {
  const selects = { left: byId('tangents-left', HTMLSelectElement), right: byId('tangents-right', HTMLSelectElement) };
  for (const [side, select] of Object.entries(selects) as Array<['left' | 'right', HTMLSelectElement]>) {
    select.replaceChildren(...TANGENT_SOURCES.map((source) => new Option('', source)));
    select.addEventListener('change', () =>
      store.update((scene) => ({ ...scene, tangents: { ...scene.tangents, [side]: select.value as TangentSource } })),
    );
  }
  const name = () => {
    for (const select of Object.values(selects)) for (const option of select.options) option.text = t(`controls.tangents.${option.value}`);
  };
  name();
  onLanguage(name);
  return () => {
    const { scene } = store.state;
    const sources = options.tangentSources(scene.mesh);
    for (const [side, select] of Object.entries(selects) as Array<['left' | 'right', HTMLSelectElement]>) {
      for (const option of select.options) option.disabled = !sources.includes(option.value as TangentSource);
      select.disabled = sources.length < 2;
      select.value = scene.tangents[side];
    }
  };
}

/** Each side's mip level: the GPU's, a bias, or a forced level (src/scene/levels.ts). */
function bindLevelSelects(store: Store, levelCount: (format: NormalFormat) => number | undefined): () => void {
  const selects = { left: byId('level-left', HTMLSelectElement), right: byId('level-right', HTMLSelectElement) };
  for (const [side, select] of Object.entries(selects) as Array<['left' | 'right', HTMLSelectElement]>) {
    select.replaceChildren(...LEVEL_CHOICES.map((choice) => new Option('', levelCode(choice))));
    select.addEventListener('change', () =>
      store.update((scene) => {
        const level = levelOf(select.value) ?? AUTO_LEVEL;
        return { ...scene, level: { ...(scene.level ?? DEFAULT_LEVELS), [side]: level } };
      }),
    );
  }
  const name = () => {
    for (const select of Object.values(selects))
      for (const option of select.options) {
        const choice = levelOf(option.value) ?? AUTO_LEVEL;
        if (choice.kind === 'auto') option.text = t('controls.level.auto');
        else if (choice.kind === 'bias')
          option.text = t('controls.level.bias', { bias: choice.bias > 0 ? `+${choice.bias}` : `−${-choice.bias}` });
        else option.text = t('controls.level.level', { level: choice.level });
      }
  };
  name();
  onLanguage(name);
  return () => {
    const { level = DEFAULT_LEVELS, maps } = store.scene;
    selects.left.value = levelCode(level.left);
    selects.right.value = levelCode(level.right);
    // A level the side's map does not have is shown greyed (textureLod would clamp it to the last).
    for (const [side, select] of Object.entries(selects) as Array<['left' | 'right', HTMLSelectElement]>) {
      const format = maps[side];
      const count = format ? levelCount(format) : undefined;
      for (const option of select.options) {
        const choice = levelOf(option.value);
        option.disabled = choice?.kind === 'level' && count !== undefined && choice.level >= count;
      }
    }
  };
}

/** Anisotropic filtering of the normal map: off or a degree; disabled, and the note says why, where the context has no extension for it. */
function bindAnisotropy(store: Store, maxAnisotropy: () => number): () => void {
  const select = byId('anisotropy', HTMLSelectElement);
  const note = byId('anisotropy-note', HTMLParagraphElement);
  select.replaceChildren(...ANISOTROPY_DEGREES.map((degree) => new Option('', String(degree))));
  select.addEventListener('change', () => store.update((scene) => ({ ...scene, anisotropy: Number(select.value) })));
  const show = () => {
    for (const option of select.options)
      option.text = option.value === '1' ? t('controls.anisotropy.off') : t('controls.anisotropy.degree', { degree: option.value });
    const max = maxAnisotropy();
    select.disabled = max < 1;
    select.value = String(store.scene.anisotropy ?? 1);
    const why = max < 1 ? t('controls.anisotropy.missing') : max < 16 ? t('controls.anisotropy.capped', { max }) : '';
    note.textContent = why;
    note.hidden = why === '';
  };
  onLanguage(show);
  return show;
}

/** What a scene keeps of the lab-only choices where the page's shader lacks their code (`has`): nothing. */
export function withoutLabOnly(scene: Scene, has: (define: string) => boolean): Scene {
  const effects = {
    ...scene.effects,
    toksvig: scene.effects.toksvig && has('TOKSVIG'),
    geometricAA: scene.effects.geometricAA && has('GEOMETRIC_AA'),
  };
  return { ...scene, effects, level: has('FORCE_LEVEL') ? scene.level : undefined };
}

/** Binds the controls; `renameFormats` writes the formats and level menus again (a slot's content changed). */
export function bindControls(store: Store, canvas: HTMLCanvasElement, options: ControlsOptions): { renameFormats: () => void } {
  const { shader } = options;
  // Which lab-only code the page's shader has, looked for once per text (not on every change of the scene: the turntable changes it every frame).
  const LAB_ONLY = ['TOKSVIG', 'GEOMETRIC_AA', 'FORCE_LEVEL'];
  let present = new Set<string>();
  const lookForLabOnly = () => (present = new Set(LAB_ONLY.filter((define) => !shader || shader.fragment.source.includes(define))));
  lookForLabOnly();
  const has = (define: string) => present.has(define);
  const levelSelects = ['level-left', 'level-right'].map((id) => byId(id, HTMLSelectElement));
  const labOnlyNotes = ['lab-only-effects', 'lab-only-levels'].map((id) => byId(id, HTMLParagraphElement));
  const effectBoxes = new Map<EffectName, HTMLInputElement>(EFFECT_NAMES.map((name) => [name, byId(`fx-${name}`, HTMLInputElement)]));
  const meshSelect = byId('mesh', HTMLSelectElement);
  const overlayAt = byId('overlay-at', HTMLSelectElement);
  const overlayLength = byId('overlay-length', HTMLInputElement);
  const overlayOnTop = byId('overlay-on-top', HTMLInputElement);
  const mapSelect = byId('map-builtin', HTMLSelectElement);
  const leftSelect = byId('map-left', HTMLSelectElement);
  const rightSelect = byId('map-right', HTMLSelectElement);
  const deviceSelect = byId('device', HTMLSelectElement);
  const shininess = byId('shininess', HTMLInputElement); // log2 of the exponent: even steps across 4…512
  const shininessValue = byId('shininess-value', HTMLOutputElement);
  const azimuth = byId('light-azimuth', HTMLInputElement);
  const elevation = byId('light-elevation', HTMLInputElement);
  const azimuthValue = byId('light-azimuth-value', HTMLOutputElement);
  const elevationValue = byId('light-elevation-value', HTMLOutputElement);

  meshSelect.replaceChildren(...MESH_NAMES.map((name) => new Option('', name)));
  mapSelect.replaceChildren(...BUILT_IN_MAPS.map((map) => new Option('', map.id)));
  deviceSelect.replaceChildren(new Option('', ''), ...DEVICE_PROFILES.map((profile) => new Option('', profile)));
  for (const select of [leftSelect, rightSelect]) {
    const options = NORMAL_FORMAT_NAMES.map((format) => new Option('', format));
    if (select === rightSelect) options.push(new Option('', 'none'));
    select.replaceChildren(...options);
  }
  // The options' words, in the page's language: written now and again on every change of language.
  // With a device chosen, the formats menus say which compressed formats it samples natively (the words come
  // with its texts); where this browser lacks one the device has, the status line says so.
  let namedFor: DeviceProfile | undefined;
  const nameOptions = () => {
    const { device } = store.scene;
    namedFor = device;
    for (const option of meshSelect.options) option.text = t(`controls.mesh.${option.value}`);
    for (const option of mapSelect.options) option.text = BUILT_IN_MAPS.find((map) => map.id === option.value)!.label[language()];
    for (const option of deviceSelect.options) option.text = t(`controls.device.${option.value || 'browser'}`);
    for (const select of [leftSelect, rightSelect]) {
      for (const option of select.options) {
        if (option.value === 'none') {
          option.text = t('controls.right.none');
          continue;
        }
        const format = option.value as NormalFormat;
        const texture = NORMAL_FORMATS[format].texture;
        const given = options.formatName?.(format);
        option.text = given
          ? say(given)
          : device && extensionOf(texture)
            ? t(samples(device, texture) ? 'profiles.menu.native' : 'profiles.menu.cpu', { format: formatLabel(format) })
            : formatLabel(format);
      }
    }
  };
  nameOptions();
  onLanguage(nameOptions);

  const difference = attachDifferenceControls((differenceScale) => store.update((scene) => ({ ...scene, differenceScale })));
  const debug = attachDebugControls((channel) => store.update((scene) => ({ ...scene, debug: channel })));
  const setView = (view: View) => store.update((scene) => ({ ...scene, view }));
  const divider = attachDivider({
    divider: byId('divider', HTMLDivElement),
    track: canvas,
    onChange: (fraction) => store.update((scene) => ({ ...scene, maps: { ...scene.maps, divider: fraction } })),
  });

  const showTangents = bindTangentSelects(store, options);
  const showLevels = bindLevelSelects(store, (format) => options.levelCount?.(format));
  const showAnisotropy = bindAnisotropy(store, () => options.maxAnisotropy());
  const show = () => {
    const { scene, passes } = store.state;
    deviceSelect.value = scene.device ?? '';
    if (scene.device !== namedFor) nameOptions();
    for (const [name, box] of effectBoxes) box.checked = scene.effects[name];
    effectBoxes.get('errorView')!.disabled = !scene.effects.normalMap;
    mapSelect.value = scene.map;
    leftSelect.value = scene.maps.left;
    rightSelect.value = scene.maps.right ?? 'none';
    meshSelect.value = scene.mesh;
    for (const option of meshSelect.options) if (option.value === 'model') option.disabled = options.tangentSources('model').length === 0;
    showTangents();
    showLevels();
    showAnisotropy();
    overlayAt.value = scene.overlay.at;
    overlayLength.value = String(scene.overlay.length);
    overlayOnTop.checked = scene.overlay.onTop;
    shininess.value = String(Math.log2(scene.shininess));
    shininessValue.textContent = String(Math.round(scene.shininess));
    shininess.disabled = !scene.effects.specular;
    // Both widen the highlight: without it they mean nothing (and the plan leaves them out).
    effectBoxes.get('toksvig')!.disabled = !scene.effects.specular || !scene.effects.normalMap || !has('TOKSVIG');
    effectBoxes.get('geometricAA')!.disabled = !scene.effects.specular || !has('GEOMETRIC_AA');
    for (const select of levelSelects) select.disabled = !has('FORCE_LEVEL');
    for (const note of labOnlyNotes) note.hidden = has('TOKSVIG') && has('FORCE_LEVEL');
    azimuth.value = String(Math.round(scene.view.lightAzimuth));
    elevation.value = String(Math.round(scene.view.lightElevation));
    azimuthValue.textContent = azimuth.value;
    elevationValue.textContent = elevation.value;
    divider.show(passes.length > 1 ? passes[0].to : null);
    difference.show({ on: scene.effects.differenceView, possible: planDifference(scene) !== null, scale: scene.differenceScale });
    debug.show(scene.debug);
    // A link or a step's shader without the code: the choice is dropped (after this change has reached everyone).
    const drops =
      (scene.effects.toksvig && !has('TOKSVIG')) ||
      (scene.effects.geometricAA && !has('GEOMETRIC_AA')) ||
      (scene.level !== undefined && !has('FORCE_LEVEL'));
    if (drops) queueMicrotask(() => store.update((current) => withoutLabOnly(current, has)));
  };
  store.subscribe(show);
  shader?.addEventListener('change', () => {
    lookForLabOnly();
    show();
  });

  for (const [name, box] of effectBoxes) {
    box.addEventListener('change', () => store.update((scene) => ({ ...scene, effects: { ...scene.effects, [name]: box.checked } })));
  }
  meshSelect.addEventListener('change', () =>
    store.update((scene) => {
      const mesh = meshSelect.value as MeshName;
      // The hard cases stand in a row: look at them from the front, from further away.
      const view = mesh === 'hard-cases' ? { ...scene.view, yaw: 0, pitch: 0, distance: 11 } : scene.view;
      // Another mesh draws its own tangents (only a brought model has others).
      const model =
        mesh === 'model'
          ? { tangents: scene.tangents, normalScale: options.modelNormalScale() }
          : { tangents: { left: 'own', right: 'own' } as const, normalScale: undefined };
      return {
        ...scene,
        mesh,
        view,
        ...model,
        effects: { ...scene.effects, normalMatrix: mesh === 'hard-cases' || scene.effects.normalMatrix },
      };
    }),
  );
  overlayAt.addEventListener('change', () =>
    store.update((scene) => ({ ...scene, overlay: { ...scene.overlay, at: overlayAt.value as 'vertices' | 'faces' } })),
  );
  overlayLength.addEventListener('input', () =>
    store.update((scene) => ({ ...scene, overlay: { ...scene.overlay, length: Number(overlayLength.value) } })),
  );
  overlayOnTop.addEventListener('change', () =>
    store.update((scene) => ({ ...scene, overlay: { ...scene.overlay, onTop: overlayOnTop.checked } })),
  );
  mapSelect.addEventListener('change', () => store.update((scene) => ({ ...scene, map: mapSelect.value as BuiltInMapId })));
  // The device's sentences come with its texts: the scene changes once they are in (or could not be had).
  deviceSelect.addEventListener('change', () => {
    const device = (deviceSelect.value || undefined) as DeviceProfile | undefined;
    void loadTexts('profiles').then(() => store.update((scene) => ({ ...scene, device })));
  });
  leftSelect.addEventListener('change', () =>
    store.update((scene) => ({ ...scene, maps: { ...scene.maps, left: leftSelect.value as NormalFormat } })),
  );
  rightSelect.addEventListener('change', () =>
    store.update((scene) => ({
      ...scene,
      maps: { ...scene.maps, right: rightSelect.value === 'none' ? null : (rightSelect.value as NormalFormat) },
    })),
  );
  shininess.addEventListener('input', () =>
    store.update((scene) => ({ ...scene, shininess: clampShininess(2 ** Number(shininess.value)) })),
  );
  azimuth.addEventListener('input', () => setView({ ...store.scene.view, lightAzimuth: Number(azimuth.value) }));
  elevation.addEventListener('input', () => setView({ ...store.scene.view, lightElevation: Number(elevation.value) }));
  byId('reset-view', HTMLButtonElement).addEventListener('click', () => setView({ ...DEFAULT_VIEW }));
  attachOrbit({ element: canvas, getView: () => store.scene.view, onChange: setView });
  show();
  return {
    renameFormats: () => {
      nameOptions();
      showLevels();
    },
  };
}
