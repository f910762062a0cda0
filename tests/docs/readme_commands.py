#!/usr/bin/python3
"""Runs every command of every README's ```sh blocks as a user types them, one scratch folder
per README (its blocks in order, as in one shell session), the tree linked in (build/, configs/,
data/, sdk/, tools/, tests/) and build/bin on PATH. Nothing goes through a shell: each line is
split as sh would split it (shlex) and run from an argv array.

What a line needs, a table below says, each with its reason:
  - a line that runs until Ctrl-C (echo without -n, hz, pub -r, record -a) runs 3 s, must still
    run, then gets SIGINT and must exit 0;
  - a tool that needs a running host gets the one its README names;
  - `cmd &` runs beside the block's next lines and must exit 0 when they are done;
  - a few lines are run elsewhere in the suite, or need what no test machine has; they are
    named with the test that runs them instead (a placeholder such as your_node, a Slurm
    partition, the set-up script CI itself runs).

  readme_commands.py SOURCE_DIR BUILD_DIR [--only README]
"""
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import select
import tempfile
import time
import urllib.request

SRC, BUILD = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
ONLY = sys.argv[sys.argv.index('--only') + 1] if '--only' in sys.argv else None

# the host the catsim-topic block names in the README's text before it
TOOL_HOST = 'build/bin/catsim-host configs/neighborhood.yaml driver:=none --rtf 1'

# lines run elsewhere, or needing what a test machine lacks: (pattern, reason)
ELSEWHERE = [
    (r'^bash tools/setup\.sh', 'CI runs it: .ci/run calls `bash tools/setup.sh test`, whose last step is this suite'),
    (r'--slurm', 'a Slurm partition: tests/tools/slurm_sweep.sh runs this sweep as a job array on a one-node cluster'),
    (r'^roscore|rosrun your_package|paper_velocity_control_ros\.yaml',
     'ROS 1 and a node of your own: tests/plugins/ros1_bridge/ros_bridge.sh runs roscore, this scenario and a roscpp '
     'and a rospy node'),
    (r'paper_velocity_control_ros2\.yaml|^ros2 ',
     'ROS 2 and a node of your own: tests/plugins/ros2_bridge/paper_ros2.sh runs this scenario with a Fast-DDS node '
     '(ROS 2\'s default vendor) in lock step and free-running'),
    (r'^build/bin/bench_|tests/bench/bench_',
     'every benchmark runs in the suite (its `bench: ... runs` test, tests/bench/CMakeLists.txt)'),
    (r'^cmake |^ctest --test-dir|/opt/catsim|<catsim prefix>|^build/(bag_summary|embed_cruise|external_velocity) ',
     'tests/sdk/out_of_tree.sh installs catsim to a fresh prefix and builds, tests and runs every SDK example '
     'against it'),
]

# lines that run until Ctrl-C
STREAMS = [r'catsim-topic echo (?!.*-n )', r'catsim-topic hz', r'catsim-topic pub .* -r ', r'catsim-bag record ']
# lines that serve a page until Ctrl-C: it must answer over HTTP
SERVERS = [r'^build/bin/catsim-view ']
# lines that talk to a running host
NEEDS_HOST = [r'catsim-topic ', r'catsim-bag record ', r'catsim-bag play ']


def readmes():
    out = []
    for root, dirs, files in os.walk(SRC):
        dirs[:] = [d for d in dirs if d not in ('.git', 'node_modules', 'build') and not d.startswith('build')]
        if 'README.md' in files:
            out.append(os.path.relpath(os.path.join(root, 'README.md'), SRC))
    return sorted(out, key=lambda p: (p != 'README.md', p))


def blocks(path):
    """(line number, [command]) of each ```sh block; a command is {text, line} or a heredoc
    {write: FILE, body: TEXT, line}"""
    lines = open(os.path.join(SRC, path)).read().split('\n')
    i = 0
    while i < len(lines):
        if lines[i].strip() != '```sh':
            i += 1
            continue
        start, i, cmds = i + 1, i + 1, []
        while i < len(lines) and lines[i].strip() != '```':
            text, at = lines[i], i + 1
            while text.endswith('\\') and i + 1 < len(lines):
                i += 1
                text = text[:-1] + ' ' + lines[i].strip()
            m = re.match(r"^cat > (\S+) <<'(\w+)'$", text.strip())
            if m:
                body = []
                i += 1
                while i < len(lines) and lines[i] != m.group(2):
                    body.append(lines[i])
                    i += 1
                cmds.append({'write': m.group(1), 'body': '\n'.join(body) + '\n', 'line': at})
            elif text.strip() and not text.strip().startswith('#'):
                cmds.append({'text': text.strip(), 'line': at})
            i += 1
        yield start, cmds
        i += 1


class Session:
    def __init__(self, readme):
        self.readme = readme
        self.dir = tempfile.mkdtemp(prefix='catsim_readme_')
        for d in ('configs', 'data', 'sdk', 'tools', 'tests'):
            os.symlink(os.path.join(SRC, d), os.path.join(self.dir, d))
        os.symlink(BUILD, os.path.join(self.dir, 'build'))
        self.env = dict(os.environ, PATH=os.path.join(BUILD, 'bin') + ':' + os.environ.get('PATH', ''))
        self.env.pop('CATSIM_PLUGIN_PATH', None)
        self.host = None
        self.background = []
        self.failures, self.ran, self.skipped = [], 0, []

    def where(self, c):
        return f"{self.readme}:{c['line']}"

    def fail(self, c, why):
        self.failures.append(f"{self.where(c)}: {c.get('text', c.get('write'))}: {why}")
        print('FAIL', self.failures[-1], flush=True)

    def spawn(self, argv, env, merged=False):
        return subprocess.Popen(argv, cwd=self.dir, env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT if merged else subprocess.PIPE, text=True,
                                start_new_session=True)

    def start_tool_host(self):
        if self.host:
            return
        argv = shlex.split(self.tool_host_line())
        self.host = self.spawn(argv, self.env)
        deadline = time.time() + 20
        while time.time() < deadline and not (os.path.exists('/dev/shm/iceoryx_mgmt') or os.path.exists('/tmp/catsim-host.doorbell')):
            time.sleep(0.1)
        time.sleep(1.0)

    def tool_host_line(self):
        if self.readme == 'plugins/velinjector/README.md':
            # the README's own entry, waiting for /execute, on a car of the empty world
            os.makedirs(os.path.join(self.dir, 'x'), exist_ok=True)
            text = open(os.path.join(SRC, self.readme)).read()
            entry = re.search(r'```yaml\n(plugins:\n.*?)```', text, re.S).group(1)
            entry = entry.replace('wait_for_execute: false', 'wait_for_execute: true')
            with open(os.path.join(self.dir, 'x', 'velinjector.yaml'), 'w') as f:
                f.write('vehicles: [{robot: leader}]\n' + entry + '  - {plugin: physics_kinematic}\n')
            return 'build/bin/catsim-host x/velinjector.yaml --rtf 1'
        return TOOL_HOST

    def stop(self, p, what, c):
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGINT)
        try:
            out, err = p.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            out, err = p.communicate()
            self.fail(c, f'{what} did not stop within 30 s of Ctrl-C')
            return
        if p.returncode != 0:
            self.fail(c, f'{what} exited {p.returncode}: {err.strip()[-400:]}')

    def end_block(self, last):
        for p, c in self.background:
            try:
                p.wait(timeout=300)
            except subprocess.TimeoutExpired:
                pass
            self.stop(p, 'the background command', c)
        self.background = []
        if self.host:
            self.stop(self.host, 'the host the tools talked to', last)
            self.host = None

    def prepare(self, text):
        """what a line assumes a user has done before it"""
        if 'reindex run.bag.active' in text:
            # "after a crash": a recording killed with SIGKILL leaves run.bag.active (run.bag stays)
            p = self.spawn(['build/bin/catsim-host', 'configs/neighborhood.yaml', '--rtf', '1', '--no-broker',
                            '--record', 'run.bag'], self.env)
            time.sleep(3)
            os.killpg(p.pid, signal.SIGKILL)
            p.communicate()
        if 'python_module:=my_law.py' in text and not os.path.exists(os.path.join(self.dir, 'my_law.py')):
            # "your own law": the tutorial's, under the names the line gives
            law = open(os.path.join(SRC, 'sdk/examples/python/tutorial_law.py')).read()
            with open(os.path.join(self.dir, 'my_law.py'), 'w') as f:
                f.write(law.replace('class TutorialLaw', 'class MyLaw'))

    def serve(self, c, tokens, env):
        """the viewer: its page answers at the address it prints, then Ctrl-C ends it and its run"""
        p = self.spawn(tokens, env, merged=True)
        url, seen, deadline = None, '', time.time() + 60
        while time.time() < deadline and p.poll() is None and not url:
            ready, _, _ = select.select([p.stdout], [], [], 1.0)
            if ready:  # what is there, unbuffered (a readline would keep the rest from select)
                seen += os.read(p.stdout.fileno(), 65536).decode(errors='replace')
                m = re.search(r'(http://127\.0\.0\.1:\d+/)', seen)
                url = m.group(1) if m else None
        if not url:
            os.killpg(p.pid, signal.SIGKILL)
            out, _ = p.communicate()
            self.fail(c, f'printed no address in 60 s: {(seen + out)[-400:]}')
            return
        time.sleep(2)  # a watched run going at real time
        try:
            page = urllib.request.urlopen(url, timeout=10).read().decode()
            if '<html' not in page.lower():
                self.fail(c, f'{url} gave no page')
        except OSError as e:
            self.fail(c, f'{url}: {e}')
        self.stop(p, 'the viewer', c)

    def run(self, c):
        if 'write' in c:
            with open(os.path.join(self.dir, c['write']), 'w') as f:
                f.write(c['body'])
            return
        text = c['text']
        for pattern, reason in ELSEWHERE:
            if re.search(pattern, text):
                self.skipped.append((self.where(c), text, reason))
                print(f"run elsewhere  {self.where(c)}: {text}\n    {reason}", flush=True)
                return
        tokens = shlex.split(text, comments=True)
        bg = tokens[-1] == '&'
        if bg:
            tokens.pop()
        env = dict(self.env)
        while tokens and re.match(r'^[A-Z_]+=', tokens[0]):
            k, v = tokens.pop(0).split('=', 1)
            env[k] = v
        self.prepare(text)
        if any(re.search(p, text) for p in NEEDS_HOST) and not self.background:
            self.start_tool_host()
        self.ran += 1
        print(f"run  {self.where(c)}: {text}", flush=True)
        if bg:
            self.background.append((self.spawn(tokens, env), c))
            time.sleep(1.0)
            return
        if any(re.search(p, text) for p in SERVERS):
            self.serve(c, tokens, env)
            return
        if any(re.search(p, text) for p in STREAMS):
            p = self.spawn(tokens, env)
            time.sleep(3)
            if p.poll() is not None:
                out, err = p.communicate()
                self.fail(c, f'ended by itself (exit {p.returncode}) instead of running until Ctrl-C: {err[-400:]}')
                return
            os.killpg(p.pid, signal.SIGINT)
            out, err = p.communicate(timeout=30)
            if p.returncode != 0:
                self.fail(c, f'exit {p.returncode} after Ctrl-C: {err[-400:]}')
            elif 'echo' in text and not out.strip():
                self.fail(c, 'printed nothing in 3 s')
            return
        try:
            r = subprocess.run(tokens, cwd=self.dir, env=env, capture_output=True, text=True, timeout=900)
        except subprocess.TimeoutExpired:
            self.fail(c, 'still running after 900 s')
            return
        if r.returncode != 0:
            self.fail(c, f'exit {r.returncode}: {r.stderr.strip()[-600:]}')


def main():
    total_failures, total_ran, total_skipped = [], 0, 0
    for readme in readmes():
        if ONLY and readme != ONLY:
            continue
        s = Session(readme)
        try:
            for _, cmds in blocks(readme):
                # a block with a line run elsewhere is run there whole (its other lines need that one)
                elsewhere = next((r for c in cmds for p, r in ELSEWHERE if re.search(p, c.get('text', ''))), None)
                for c in cmds:
                    if elsewhere:
                        s.skipped.append((s.where(c), c.get('text', c.get('write')), elsewhere))
                        print(f"run elsewhere  {s.where(c)}: {c.get('text', c.get('write'))}\n    {elsewhere}",
                              flush=True)
                    else:
                        s.run(c)
                if cmds:
                    s.end_block(cmds[-1])
        finally:
            s.end_block({'line': 0, 'text': '(end)'})
            shutil.rmtree(s.dir, ignore_errors=True)
        total_failures += s.failures
        total_ran += s.ran
        total_skipped += len(s.skipped)
    # the host the README names for its tools is there, word for word
    if not ONLY and TOOL_HOST not in open(os.path.join(SRC, 'README.md')).read():
        total_failures.append(f'README.md no longer names the host its tools talk to: {TOOL_HOST}')
    print(f"{total_ran} commands run, {total_skipped} run elsewhere; {len(total_failures)} failed")
    for f in total_failures:
        print('FAIL', f)
    return 1 if total_failures or total_ran == 0 else 0


if __name__ == '__main__':
    sys.exit(main())
