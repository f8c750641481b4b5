/**
 * A build's memory budget (`options.maxBytes`). Every builder counts what it
 * allocates, the finished structure and its queues and temporaries alike,
 * before it allocates it, so a scene that would need gigabytes stops with a
 * RangeError that says what grew and which option to change, instead of
 * aborting Node or running for minutes first.
 *
 * Counting is by hand (typed arrays: length x bytes an element; plain JS
 * arrays and objects: an estimate of their size in V8), which is enough to
 * keep the real heap within a small factor of the budget.
 */

/** V8's cost of a small JS array or object slot, for estimates of plain-array temporaries. */
export const JS_SLOT_BYTES = 8;

export class Budget {
  /** Bytes counted so far (live or peak, as the builder counts them). */
  used = 0;

  /**
   * @param structure names the structure in the message ("octree")
   * @param maxBytes the budget (options.maxBytes)
   * @param advice what to change when it runs out ("raise options.leafSize or lower options.maxDepth")
   */
  constructor(readonly structure: string, readonly maxBytes: number, readonly advice: string) {}

  /** Counts `bytes` more for `what`; throws a RangeError if the total passes the budget. */
  take(bytes: number, what: string): void {
    this.used += bytes;
    if (this.used > this.maxBytes) throw this.exceeded(what);
  }

  /** Gives back `bytes` (a temporary that was freed). */
  give(bytes: number): void {
    this.used -= bytes;
  }

  /** Checks that `bytes` more would fit, without counting them. */
  check(bytes: number, what: string): void {
    if (this.used + bytes > this.maxBytes) {
      this.used += bytes;
      throw this.exceeded(what);
    }
  }

  private exceeded(what: string): RangeError {
    const mib = (b: number) => `${(b / (1024 * 1024)).toFixed(1)} MiB`;
    return new RangeError(
      `the ${this.structure} build needs more than options.maxBytes = ${this.maxBytes} bytes (${mib(this.maxBytes)}): ` +
      `${what} brought it to ${mib(this.used)}. ${this.advice}, or raise options.maxBytes`,
    );
  }
}
