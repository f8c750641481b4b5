/**
 * Typed arrays carved out of large shared chunks, for builds that make a few
 * short-lived arrays a node (the kd-tree's work items, event lists, side maps).
 *
 * Why: in V8 a typed array of more than 64 bytes gets its own off-heap
 * backing store, and making one costs microseconds, while a view of part of
 * an existing buffer (`subarray`) costs tens of nanoseconds. A kd SAH build
 * makes about ten such arrays a node, hundreds of thousands of nodes a mesh.
 *
 * A Chunks hands out consecutive pieces of its current chunk and starts a new
 * chunk when one is full; it never reuses memory, so every piece starts
 * zeroed, like a fresh typed array. A chunk is freed by the garbage collector
 * once no piece of it is alive: memory still grows with the scene, with at
 * most one partly used chunk a kind on top. Make one Chunks a build and drop
 * it at the end.
 */
const CHUNK_ELEMENTS = 1 << 18;

type Ctor<T> = new (length: number) => T;

class Pool<T extends Float64Array | Uint32Array | Int32Array | Uint8Array> {
  private chunk: T;
  private used = 0;

  constructor(private readonly make: Ctor<T>) {
    this.chunk = new make(0);
  }

  take(length: number): T {
    if (this.used + length > this.chunk.length) {
      // A piece bigger than a chunk gets a chunk of its own size.
      this.chunk = new this.make(Math.max(CHUNK_ELEMENTS, length));
      this.used = 0;
    }
    const piece = this.chunk.subarray(this.used, this.used + length) as T;
    this.used += length;
    return piece;
  }
}

export class Chunks {
  private readonly f64 = new Pool(Float64Array);
  private readonly u32 = new Pool(Uint32Array);
  private readonly i32 = new Pool(Int32Array);
  private readonly u8 = new Pool(Uint8Array);

  float64(length: number): Float64Array { return this.f64.take(length); }
  uint32(length: number): Uint32Array { return this.u32.take(length); }
  int32(length: number): Int32Array { return this.i32.take(length); }
  uint8(length: number): Uint8Array { return this.u8.take(length); }
}
