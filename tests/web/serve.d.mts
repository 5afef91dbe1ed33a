// Types of serve.mjs, for the TypeScript tests.
export interface Served {
  url: string;
  stats: { requests: number; bytes: number; paths: string[] };
  close(): Promise<void>;
}
export function serve(dir: string, options?: { gzip?: boolean }): Promise<Served>;
