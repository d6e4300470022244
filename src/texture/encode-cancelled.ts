/** An encode stopped on request (Cancel, another map, a progress callback saying stop): not a failure. */
export class EncodeCancelled extends Error {
  override readonly name = 'EncodeCancelled';
}
