"""Seen failing: every property against deliberately broken toolkits.

The broken toolkits are the mutant catalog's entries whose used_by names this
script (mutants/catalog/*.json: the mutation suite's mutants and the
seen-failing set). Configuring a build writes each entry's mutated copy to
<build>/mutants/<id>/<file>; this script builds a scratch project (never
touching lib/) with one variant library per entry -- the copy plus the real
sources of every other file -- and links the property test objects of that
build (cmake --build <build> --target properties_<unit>) and the reference
layer's archive (differential/reference) against each. With
--run it builds, runs every suite against every variant and prints, per bug,
the properties that failed and, per property, the bugs it caught. The shrunk
counterexamples are in <scratch>/out/<bug>/<unit>.txt. README.md ("Seen
failing") was written from a run of this script.

  python3 properties/tools/seen_failing.py --build build/release --run
"""
import argparse, json, os, pathlib, re, shutil, subprocess, sys

TOOL = 'properties/tools/seen_failing.py'
REPO = pathlib.Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument('--repo', default=str(REPO), help='the checkout (its lib/ is read, never edited)')
parser.add_argument('--build', default=str(REPO / 'build' / 'release'),
                    help='configured build folder: the property test objects and the catalog copies')
parser.add_argument('--scratch', default='/tmp/props-bugs', help='scratch folder for the libraries and logs')
parser.add_argument('--run', action='store_true', help='also build every variant, run every suite, print the matrix')
parser.add_argument('--only', default='', help='comma-separated catalog ids: run just these entries')
parser.add_argument('--out', default='', help='with --run, also write the matrix as markdown to this file '
                    '(e.g. properties/results/seen-failing.md)')
args = parser.parse_args()
repo = pathlib.Path(args.repo).resolve()
build = pathlib.Path(args.build).resolve()
root = pathlib.Path(args.scratch)
root.mkdir(parents=True, exist_ok=True)
files = sorted(p.name for p in (repo / 'lib' / 'src').glob('*.cc'))

# The catalog's entries for this tool: (id, library file name, its mutated copy).
bugs = []
for catalog in sorted((repo / 'mutants' / 'catalog').glob('*.json')):
    for entry in json.loads(catalog.read_text())['mutants']:
        if TOOL not in entry.get('used_by', []):
            continue
        if args.only and entry['id'] not in args.only.split(','):
            continue
        copy = build / 'mutants' / entry['id'] / entry['file']
        if not copy.exists():
            sys.exit(f'{copy} is missing: configure {build} with this checkout (it writes the catalog\'s copies)')
        bugs.append((entry['id'], pathlib.Path(entry['file']).name, copy))

# Every unit's suite that the build holds (properties_generators tests the generators, not the toolkit).
tests = sorted(d.name[len('properties_'):-len('_objects.dir')]
               for d in (build / 'properties' / 'CMakeFiles').glob('properties_*_objects.dir')
               if d.name != 'properties_generators_objects.dir')
if not tests:
    sys.exit(f'no property test objects in {build}: build the properties_<unit> targets first')
reference = build / 'differential' / 'reference' / 'libtransforms_reference.a'
if not reference.exists():
    sys.exit(f'{reference} is missing: build the transforms_reference target first')
cm = ['cmake_minimum_required(VERSION 3.25)', 'project(props_bugs CXX)', 'set(CMAKE_CXX_STANDARD 20)',
      'set(CMAKE_BUILD_TYPE Release)', 'find_package(GTest REQUIRED)', 'find_package(rapidcheck REQUIRED)',
      f'include_directories({repo}/lib/include {repo}/lib/src)']
for f in files:
    cm.append(f'add_library(base_{f[:-3]} OBJECT {repo}/lib/src/{f})')
for name, f, copy in bugs:
    tag = re.sub(r'[^A-Za-z0-9_]', '_', name)
    objs = ' '.join(f'$<TARGET_OBJECTS:base_{x[:-3]}>' for x in files if x != f)
    cm.append(f'add_library(lib_{tag} STATIC {copy} {objs})')
    for t in tests:
        obj = f'{build}/properties/CMakeFiles/properties_{t}_objects.dir/{t}_properties.cc.o'
        cm.append(f'add_executable({t}__{tag} {obj})')
        cm.append(f'target_link_libraries({t}__{tag} PRIVATE lib_{tag} {reference} rapidcheck GTest::gtest '
                  'GTest::gtest_main)')
(root / 'CMakeLists.txt').write_text('\n'.join(cm) + '\n')
(root / 'bugs.txt').write_text('\n'.join(b[0] for b in bugs) + '\n')
print(len(bugs), 'bugs written to', root)

if args.run:
    subprocess.run(['cmake', '-S', str(root), '-B', str(root / 'build'), '-G', 'Ninja'], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run(['cmake', '--build', str(root / 'build'), '-j2'], check=True, stdout=subprocess.DEVNULL)
    # The objects find their regression files by a path relative to the build
    # folder (a shared compiler cache rewrites absolute paths); name the folder.
    env = dict(os.environ, TRANSFORMS_PROPERTY_REGRESSIONS=str(repo / 'properties' / 'regressions'))
    caught = {}
    for name, _, _ in bugs:
        tag = re.sub(r'[^A-Za-z0-9_]', '_', name)
        (root / 'out' / name).mkdir(parents=True, exist_ok=True)
        failed = []
        for t in tests:
            run = subprocess.run([str(root / 'build' / f'{t}__{tag}')], capture_output=True, text=True, timeout=600,
                                 env=env)
            (root / 'out' / name / f'{t}.txt').write_text(run.stdout + run.stderr)
            failed += re.findall(r'\[  FAILED  \] (\S+) \(', run.stdout)
        caught[name] = failed
        print(f'{name:38s} {len(failed):3d}  {" ".join(failed)}')
    missed = [n for n, f in caught.items() if not f]
    print('bugs no property caught:', missed or 'none')
    if args.out:
        what = {b[0]: '' for b in bugs}
        for catalog in sorted((repo / 'mutants' / 'catalog').glob('*.json')):
            for entry in json.loads(catalog.read_text())['mutants']:
                if entry['id'] in what:
                    what[entry['id']] = f"{entry['bug']} ({entry['file']}, {catalog.name})".replace('|', '\\|')
        command = ' '.join(['properties/tools/seen_failing.py', '--run'] +
                           ([f'--only {args.only}'] if args.only else []))
        lines = [f'# Seen failing: {len(bugs)} deliberate bugs against the property suites', '',
                 f'Generated by `{command}` (see its `--help`); do not edit by hand. Suites run: '
                 + ', '.join(f'properties_{t}' for t in tests) + ' (seed and case count their defaults).', '',
                 '| bug | what it breaks | properties that failed |', '|---|---|---|']
        for name, failed in caught.items():
            lines.append(f'| `{name}` | {what[name]} | {len(failed)}: '
                         + ', '.join(f'`{f}`' for f in failed) + ' |')
        lines += ['', 'Bugs no property caught: ' + (', '.join(missed) if missed else 'none') + '.']
        pathlib.Path(args.out).write_text('\n'.join(lines) + '\n')
    sys.exit(1 if missed else 0)
