/**
 * The one table of the page's texts: every section joined, each key once. Importing this module
 * installs the table for `t()`.
 */
import { installTable, type Entry, type Section } from './i18n';
import { common } from './strings/common';
import { cost } from './strings/cost';
import { exercise } from './strings/exercise';
import { controls } from './strings/controls';
import { files } from './strings/files';
import { formats } from './strings/formats';
import { lesson } from './strings/lesson';
import { page } from './strings/page';
import { status } from './strings/status';
import { views } from './strings/views';
import { workbench } from './strings/workbench';

export const SECTIONS: Readonly<Record<string, Section>> = {
  common,
  page,
  controls,
  formats,
  lesson,
  status,
  workbench,
  files,
  views,
  exercise,
  cost,
};

function join(sections: Readonly<Record<string, Section>>): Record<string, Entry> {
  const joined: Record<string, Entry> = {};
  for (const [name, section] of Object.entries(sections)) {
    for (const [key, text] of Object.entries(section)) {
      if (key in joined) throw new Error(`The text key "${key}" of section "${name}" is defined twice.`);
      joined[key] = text;
    }
  }
  return joined;
}

export const TABLE: Readonly<Record<string, Entry>> = join(SECTIONS);
installTable(TABLE);
