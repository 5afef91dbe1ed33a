// A small typed event emitter: the model's only way to tell views that something changed.

/** Listens to the events of a map `{ name: payload }`. */
export class Emitter<M extends object> {
  private readonly handlers = new Map<keyof M, Set<(p: never) => void>>();

  /** Registers a handler; returns the function that removes it. */
  on<K extends keyof M>(name: K, fn: (payload: M[K]) => void): () => void {
    let set = this.handlers.get(name);
    if (!set) {
      set = new Set();
      this.handlers.set(name, set);
    }
    set.add(fn as (p: never) => void);
    return () => set.delete(fn as (p: never) => void);
  }

  /** Calls every handler of `name` with `payload`, in registration order. */
  emit<K extends keyof M>(name: K, payload: M[K]): void {
    const set = this.handlers.get(name);
    if (!set) return;
    for (const fn of [...set]) (fn as (p: M[K]) => void)(payload);
  }
}
