// Starts tauri-driver (which starts WebKitWebDriver) once for the whole end-to-end run.
import { type ChildProcess, spawn } from "node:child_process";
import { existsSync } from "node:fs";
import { connect } from "node:net";
import { homedir } from "node:os";
import { join } from "node:path";

// scripts/e2e.sh picks free ports, so that two runs on one machine do not meet.
export const DRIVER_PORT = Number(process.env.CURVELAB_E2E_PORT ?? 4444);
const NATIVE_PORT = Number(process.env.CURVELAB_E2E_NATIVE_PORT ?? DRIVER_PORT + 1);

let driver: ChildProcess | undefined;

function driverBinary(): string {
  const cargoBin = join(homedir(), ".cargo", "bin", "tauri-driver");
  return existsSync(cargoBin) ? cargoBin : "tauri-driver";
}

function portOpen(port: number): Promise<boolean> {
  return new Promise((resolve) => {
    const socket = connect(port, "127.0.0.1");
    socket.once("connect", () => {
      socket.end();
      resolve(true);
    });
    socket.once("error", () => resolve(false));
  });
}

export async function setup(): Promise<void> {
  driver = spawn(
    driverBinary(),
    ["--port", String(DRIVER_PORT), "--native-port", String(NATIVE_PORT)],
    {
      stdio: ["ignore", "ignore", "inherit"],
    },
  );
  driver.once("error", (err) => {
    throw new Error(`could not start tauri-driver: ${err.message}`);
  });
  for (let i = 0; i < 100; i++) {
    if (await portOpen(DRIVER_PORT)) return;
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`tauri-driver did not listen on port ${DRIVER_PORT} within 10 s`);
}

export async function teardown(): Promise<void> {
  driver?.kill();
}
