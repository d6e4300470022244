/**
 * The workbench's profile table, as DOM (loaded when its panel is first opened, with its texts):
 * per device, the formats it samples natively with their size and error on the map on screen,
 * what the numbers favour, and KTX2Loader's picks for a Basis file. The numbers and the rule are
 * src/workbench/profiles.ts's (`profileTableOf`, computed by app/workbench.ts and given here). Text only, through textContent: a brought map's name is the user's.
 */
import { language, num, t } from '../i18n/i18n';
import { builtInMapById } from '../assets/manifest';
import { MADE_ELSEWHERE, NORMAL_FORMATS, type NormalFormat } from '../texture/normal-formats/registry';
import type { BasisPick, ProfileRow, ProfileTable } from '../workbench/profiles';
import { degrees, formatLabel, kib } from './messages';

/** A KTX2Loader target by name (format names, the same in both languages but RGBA32's note). */
const targetName = (target: BasisPick['target']) => t(`profiles.target.${target}`);

function element<K extends keyof HTMLElementTagNameMap>(tag: K, text = '', className = ''): HTMLElementTagNameMap[K] {
  const made = document.createElement(tag);
  if (text) made.textContent = text;
  if (className) made.className = className;
  return made;
}

function rowOf(row: ProfileRow): HTMLTableRowElement {
  const tr = element('tr');
  tr.dataset.profile = row.profile;
  const head = element('th', t(`controls.device.${row.profile}`));
  head.scope = 'row';
  const list = element('ul', '', 'profile-formats');
  for (const entry of row.formats) {
    const vars = { format: formatLabel(entry.format), size: kib(entry.gpuBytes) };
    const text = entry.figures
      ? t('profiles.entry', { ...vars, mean: degrees(entry.figures.mean), max: degrees(entry.figures.max) })
      : t(MADE_ELSEWHERE.has(entry.format) ? 'profiles.entry.elsewhere' : 'profiles.entry.missing', vars);
    const marks = [entry.format === row.smallest ? '★' : '', entry.format === row.best ? '◆' : ''].join('');
    const item = element('li', marks ? `${text} ${marks}` : text);
    item.dataset.format = entry.format;
    list.append(item);
  }
  const favoured = element('td');
  favoured.dataset.smallest = row.smallest ?? '';
  favoured.dataset.best = row.best ?? '';
  const bits = row.smallest ? NORMAL_FORMATS[row.smallest].bitsPerTexel : 0;
  const lines = [
    row.smallest ? t('profiles.smallest', { format: formatLabel(row.smallest), bits }) : '',
    row.best ? t('profiles.best', { format: formatLabel(row.best) }) : '',
  ].filter(Boolean);
  const compressed = row.formats.some((entry) => NORMAL_FORMATS[entry.format].texture !== 'rgba8');
  const nothing = t(compressed ? 'profiles.none' : 'profiles.onlyRgba8');
  favoured.append(...(lines.length ? lines : [nothing]).map((line) => element('div', line)));
  const pick = (basis: BasisPick) => {
    const cell = element('td', '', basis.against === null ? '' : basis.agrees ? 'agrees' : 'differs');
    cell.dataset.target = basis.target;
    const named = basis.against
      ? t(basis.agrees ? 'profiles.basis.same' : 'profiles.basis.differs', { target: targetName(basis.target) })
      : targetName(basis.target);
    // A built-in map's Basis file, measured: its error there and its size on the wire.
    cell.textContent = basis.figures
      ? t('profiles.basis.figures', { pick: named, mean: num(basis.figures.mean, 2), bits: num(basis.figures.fileBitsPerTexel, 1) })
      : named;
    return cell;
  };
  const formats = element('td');
  formats.append(list);
  tr.append(head, formats, favoured, pick(row.basis.uastc), pick(row.basis.etc1s));
  return tr;
}

/**
 * Renders the table for the set on screen into `body`. `measure` asks for the formats still
 * without figures (a brought map's, or any the lesson does not ship).
 */
export function renderProfiles(body: HTMLElement, data: ProfileTable, measure: (formats: NormalFormat[]) => void): void {
  const { rows, missing } = data;
  const explain = element('p', t('profiles.explain'), 'explain');
  // A built-in map by its title in the page's language («Paneles y remaches»), a brought one by its file name.
  const name = data.builtIn ? builtInMapById(data.builtIn).label[language()] : data.name;
  const source = element(
    'p',
    t(data.builtIn ? 'profiles.source.shipped' : 'profiles.source.measured', { name, effort: t(`effort.${data.quality}`) }),
  );
  source.id = 'profiles-source';
  const parts: HTMLElement[] = [explain, source];
  if (missing.length) {
    const button = element('button', t('profiles.measureMissing', { count: missing.length }));
    button.type = 'button';
    button.id = 'profiles-measure';
    button.disabled = data.allPending;
    button.addEventListener('click', () => measure(missing));
    parts.push(button);
  }
  const table = element('table', '', 'numbers');
  table.id = 'profiles-table';
  const caption = element('caption', t('profiles.caption'));
  caption.id = 'profiles-caption';
  table.append(caption);
  const head = element('tr');
  for (const key of ['profiles.col.device', 'profiles.col.formats', 'profiles.col.favoured', 'profiles.col.uastc', 'profiles.col.etc1s']) {
    const th = element('th', t(key));
    th.scope = 'col';
    head.append(th);
  }
  table.append(element('thead'), element('tbody'));
  table.tHead!.append(head);
  table.tBodies[0].append(...rows.map(rowOf));
  // Wider than a phone: it scrolls in a box of its own, named by its caption (as the page's other
  // tables). The box stays from one rendering to the next, so a scrolled table stays where it was.
  let box = body.querySelector<HTMLDivElement>(':scope > .table-scroll');
  if (!box) {
    box = element('div', '', 'table-scroll');
    box.setAttribute('role', 'region');
    box.tabIndex = 0;
    box.setAttribute('aria-labelledby', caption.id);
    body.append(box);
  }
  box.replaceChildren(table);
  for (const child of [...body.children]) if (child !== box) child.remove();
  box.before(...parts);
}
