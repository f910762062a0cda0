// Attaching, detaching or crashing a viewer never changes the host's outputs: the
// run's bag is byte-identical without a viewer, with one whose client subscribes
// to every channel (and presses nothing), and with one SIGKILLed mid-run.
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { SRC, foxglove, host, sleep, tempDir, viewer } from "./lib.mjs";

const dir = tempDir();
const scenario = join(SRC, "configs/paper_velocity_control.yaml");
const args = (out) => ["--rtf", "4", "--duration", "16", `out:=${out}`];

async function runWith(what) {
  const out = join(dir, what);
  const h = await host(scenario, args(out));
  if (what === "alone") {
    assert.equal((await h.done).code, 0, h.err);
  } else {
    const v = await viewer(["--host", h.pid_]);
    const c = await foxglove(v.ws);
    for (const topic of c.channels.keys()) c.sub(topic);
    await sleep(1500);
    if (what === "killed") {
      v.kill("SIGKILL");
      await v.done;
    } else {
      c.close(); // detaches, attaches again
      const c2 = await foxglove(v.ws);
      c2.sub("/world/state");
      await sleep(500);
    }
    const hr = await h.done;
    assert.equal(hr.code, 0, h.err);
    if (what === "watched") {
      assert.equal((await v.done).code, 0, v.err);
      const got = [...c.got.values()].reduce((n, l) => n + l.length, 0);
      assert.ok(got > 500, `the viewer's client got ${got} messages`);
    }
  }
  return readFileSync(join(out, "paper.bag"));
}

const alone = await runWith("alone");
const watched = await runWith("watched");
const killed = await runWith("killed");
assert.ok(alone.length > 100000, `bag of ${alone.length} bytes`);
assert.ok(alone.equals(watched), "the bag differs with a viewer attached");
assert.ok(alone.equals(killed), "the bag differs when a viewer was killed");
console.log(`identical: the ${alone.length}-byte bag is the same alone, watched and with a killed viewer`);
