// What a watched run writes, and catsim-view's bare call: `catsim-view SCENARIO` writes the
// scenario's outputs into runs/view/NAME of the folder it starts in, never over the results
// of the scenario's own run (out:= still says where); `catsim-view` with no argument tries the
// running host (and says there is none), never prints its usage.
import assert from "node:assert/strict";
import { existsSync, mkdirSync, writeFileSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { BIN, SRC, run, tempDir } from "./lib.mjs";

// no argument, no host: the client's one line, exit 1 (usage would be exit 2)
{
  const v = run(join(BIN, "catsim-view"), []);
  const r = await v.done;
  assert.equal(r.code, 1, `exit ${r.code}: ${v.out}${v.err}`);
  assert.match(v.err, /no catsim-host is running/);
  assert.doesNotMatch(v.err, /usage:/);
}

// a watched paper run beside the results of an earlier one
const dir = tempDir();
const mine = join(dir, "runs", "paper_velocity_control");
mkdirSync(mine, { recursive: true });
writeFileSync(join(mine, "paper.bag"), "the earlier run's bag");
{
  const v = run(join(BIN, "catsim-view"), [join(SRC, "configs/paper_velocity_control.yaml"), "--port", "0", "--rtf", "50", "--duration", "3"], { cwd: dir });
  const r = await v.done;
  assert.equal(r.code, 0, v.err);
  assert.match(v.out, /the watched run writes into .*runs\/view\/paper_velocity_control/);
  assert.equal(readFileSync(join(mine, "paper.bag"), "utf8"), "the earlier run's bag", "the earlier results are kept");
  assert.ok(existsSync(join(dir, "runs", "view", "paper_velocity_control", "paper.bag")), "the watched run's bag");
}
// out:= is the user's word
{
  const there = join(dir, "there");
  const v = run(join(BIN, "catsim-view"), [join(SRC, "configs/paper_velocity_control.yaml"), "--port", "0", "--rtf", "50", "--duration", "3", `out:=${there}`], { cwd: dir });
  const r = await v.done;
  assert.equal(r.code, 0, v.err);
  assert.doesNotMatch(v.out, /the watched run writes into/);
  assert.ok(existsSync(join(there, "paper.bag")), "out:= is where the bag goes");
}
console.log("outputs: a watched run writes into runs/view/NAME; out:= is kept; no argument attaches (or says no host)");
