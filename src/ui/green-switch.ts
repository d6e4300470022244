/**
 * A brought map's green convention in the workbench (loaded with the first map brought): the
 * Worker's guess, said as the guess it is with its confidence, and the switch "Green points
 * down (DirectX)", kept per file, that has the map brought again with y turned over before it
 * is encoded. The built-in maps are OpenGL-style: for them nothing shows.
 */
import { onLanguage, t } from '../i18n/i18n';
import type { GreenReading } from '../workbench/protocol';
import { byId } from './dom';

/** A brought file's identity for its switch: the same file brought again keeps its choice. */
const fileKey = (file: File) => `${file.name}:${file.size}`;

export class GreenSwitch {
  private readonly flips = new Map<string, boolean>();
  /** The file whose guess shows, and the guess. */
  private shown: { file: File; green: GreenReading } | null = null;
  private readonly guess = byId('green-guess', HTMLParagraphElement);
  private readonly label = byId('green-switch', HTMLLabelElement);
  private readonly input = byId('green-flip', HTMLInputElement);

  /** `bringAgain`: reads and encodes the file again (with `flipFor` as the switch now says). */
  constructor(bringAgain: (file: File) => void) {
    this.input.addEventListener('change', () => {
      if (!this.shown) return;
      this.flips.set(fileKey(this.shown.file), this.input.checked);
      bringAgain(this.shown.file);
    });
    onLanguage(() => this.render());
  }

  /** Whether the file's green is to be turned over before it is encoded. */
  flipFor(file: File): boolean {
    return this.flips.get(fileKey(file)) ?? false;
  }

  /** Shows the guess for a file; null: nothing (a built-in map is shown). Another file being read hides the last one's. */
  show(file: File | null, green: GreenReading | null = null): void {
    if (file && !green) {
      if (this.shown?.file !== file) this.shown = null;
    } else {
      this.shown = file && green ? { file, green } : null;
    }
    this.render();
  }

  private render(): void {
    const shown = this.shown;
    this.guess.hidden = this.label.hidden = shown === null;
    if (!shown) return;
    this.guess.textContent = t(`profiles.green.${shown.green.convention ?? 'unsure'}`, {
      percent: Math.round(shown.green.confidence * 100),
    });
    this.input.checked = this.flipFor(shown.file);
  }
}
