// The real `reconcile serve` (the release build) for one test: a free loopback port, a scratch
// folder with a copy of a scene from `assets/scenes/` and its domain, a fresh `--db`, and the web
// app from `dist/`. It can be killed and started again on the same port and database (flow 6).
// Also a scripted language-model server that fails every call (flow 7).

import { spawn } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';

export const ROOT = path.resolve(import.meta.dirname, '..', '..');
export const BIN = process.env.RECONCILE_BIN ?? path.join(ROOT, 'target', 'release', 'reconcile');
export const WEB_DIR = process.env.RECONCILE_WEB_DIR ?? path.join(ROOT, 'dist');
export const OUT = process.env.RECONCILE_E2E_OUT ?? path.join(ROOT, 'target', 'e2e');
const SCENES = path.join(ROOT, 'assets', 'scenes');

// How long the server may take to answer /healthz after it is started.
const START_PATIENCE_MS = 30_000;

/** A loopback port that nothing listens on right now (the OS picks it). */
export async function freePort() {
  return new Promise((resolve, reject) => {
    const probe = net.createServer();
    probe.unref();
    probe.on('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolve(port));
    });
  });
}

/** Copies `assets/scenes/<name>.json` and the domain file it names into `folder`. */
function copyScene(name, folder) {
  const file = path.join(SCENES, `${name}.json`);
  const scene = JSON.parse(fs.readFileSync(file, 'utf8'));
  fs.copyFileSync(file, path.join(folder, `${name}.json`));
  if (typeof scene.domain === 'string' && !scene.domain.includes('(define')) {
    fs.copyFileSync(path.join(SCENES, scene.domain), path.join(folder, path.basename(scene.domain)));
  }
  return path.join(folder, `${name}.json`);
}

export class Server {
  /**
   * Starts `reconcile serve`. Options: `scene` (a name in assets/scenes, default the kitchen),
   * `tokens` ({operator, viewer}) or none (loopback without tokens: an operator), `llmUrl` (then
   * the language-model oracle, `RECONCILE_LLM_URL`), `robotUrl` (then a robot behind rosbridge at
   * that WebSocket address), `log` (a file the server's output goes to), `web` (false: no web
   * app, for the soak test, which needs no browser).
   */
  static async start({ scene = 'kitchen', tokens = null, llmUrl = null, robotUrl = null, log = null, web = true } = {}) {
    const folder = fs.mkdtempSync(path.join(os.tmpdir(), 'reconcile-e2e-'));
    const server = new Server();
    server.folder = folder;
    server.scene = copyScene(scene, folder);
    server.db = path.join(folder, 'reconcile.db');
    server.tokens = tokens;
    server.llmUrl = llmUrl;
    server.robotUrl = robotUrl;
    server.log = log;
    server.web = web;
    server.port = await freePort();
    server.url = `http://127.0.0.1:${server.port}`;
    await server.launch();
    return server;
  }

  async launch() {
    for (const file of this.web ? [BIN, path.join(WEB_DIR, 'index.html')] : [BIN]) {
      if (!fs.existsSync(file)) {
        throw new Error(`${file} is missing: build it first (cargo xtask test-e2e builds the server and the web app)`);
      }
    }
    const args = ['serve', '--addr', `127.0.0.1:${this.port}`, '--scene', this.scene, '--db', this.db];
    if (this.web) args.push('--web-dir', WEB_DIR);
    const env = { ...process.env, RUST_LOG: process.env.RUST_LOG ?? 'info' };
    for (const name of Object.keys(env)) {
      if (name.startsWith('RECONCILE_')) delete env[name];
    }
    if (this.robotUrl) args.push('--robot', 'rosbridge', '--rosbridge-url', this.robotUrl, '--rosbridge-max-backoff-ms', '200');
    if (this.tokens) args.push('--operator-token', this.tokens.operator, '--viewer-token', this.tokens.viewer);
    if (this.llmUrl) {
      args.push('--oracle', 'llm');
      env.RECONCILE_LLM_URL = this.llmUrl;
      env.RECONCILE_LLM_MODEL = 'scripted';
      env.RECONCILE_LLM_TIMEOUT_S = '5';
    } else {
      args.push('--oracle', 'lexical');
    }
    const output = this.log ? fs.openSync(this.log, 'a') : 'ignore';
    if (this.log) fs.appendFileSync(this.log, `\n$ reconcile ${args.join(' ')}\n`);
    this.child = spawn(BIN, args, { env, stdio: ['ignore', output, output] });
    if (typeof output === 'number') fs.closeSync(output);
    this.exited = new Promise((resolve) => this.child.once('exit', (code, signal) => resolve({ code, signal })));
    const started = Date.now();
    for (;;) {
      const exit = await Promise.race([this.exited, new Promise((r) => setTimeout(() => r(null), 100))]);
      if (exit) {
        throw new Error(`reconcile serve exited before it was healthy (${JSON.stringify(exit)}); see ${this.log}`);
      }
      if (await healthy(this.url)) return;
      if (Date.now() - started > START_PATIENCE_MS) {
        throw new Error(`reconcile serve did not answer /healthz within ${START_PATIENCE_MS / 1000} s; see ${this.log}`);
      }
    }
  }

  /** Kills the server at once (SIGKILL: no clean stop), as a crash or a pulled plug would. */
  async kill() {
    if (!this.child) return;
    this.child.kill('SIGKILL');
    await this.exited;
    this.child = null;
  }

  /** Starts the server again on the same port, scene file and database. */
  async restart() {
    await this.kill();
    await this.launch();
  }

  async stop() {
    if (this.child) {
      this.child.kill('SIGTERM');
      const stopped = await Promise.race([this.exited, new Promise((r) => setTimeout(() => r(false), 5000))]);
      if (!stopped) await this.kill();
      this.child = null;
    }
    fs.rmSync(this.folder, { recursive: true, force: true });
  }
}

async function healthy(url) {
  try {
    const response = await fetch(`${url}/healthz`, { signal: AbortSignal.timeout(1000) });
    return response.ok;
  } catch {
    return false;
  }
}

/**
 * A scripted OpenAI-compatible server on loopback that answers every request with `status` and
 * counts them. `url` is what `RECONCILE_LLM_URL` takes.
 */
export async function failingModelServer(status = 500) {
  const seen = [];
  const server = http.createServer((request, response) => {
    let body = '';
    request.on('data', (chunk) => {
      body += chunk;
    });
    request.on('end', () => {
      seen.push({ method: request.method, url: request.url, body });
      response.writeHead(status, { 'content-type': 'application/json' });
      response.end(JSON.stringify({ error: { message: 'scripted failure', type: 'server_error' } }));
    });
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address();
  return {
    url: `http://127.0.0.1:${port}/v1`,
    seen,
    close: () => new Promise((resolve) => server.close(resolve)),
  };
}
