#!/usr/bin/env bash
# cmake --install puts forage where a user's tools find it: bin/forage (which runs from there),
# the shipped experiments and descriptions, the documentation, a man page made from the help
# text that renders and names every command and option and only installed paths, and a bash
# completion that completes commands, subcommands, options and their values.
# Usage: install_test.sh BUILD_DIR
set -u
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log" 2>&1 && pass || fail "cmake --install failed: $(tail -3 "$work/install.log")"
for f in bin/forage share/man/man1/forage.1 share/bash-completion/completions/forage \
  share/forage/experiments/demo/default.toml share/forage/experiments/paper/stages.toml \
  share/forage/descriptions/sims-walker.desc share/forage/foragers/stage1-steerer-7925.genome \
  share/doc/forage/README.md; do
  [ -e "$prefix/$f" ] && pass || fail "not installed: $f"
done
expect installed-runs 0 "forage 0.1.0" "$prefix/bin/forage" --version
# The Python module, importable from the prefix with the documented PYTHONPATH (docs/python.md).
site=$(ls -d "$prefix"/lib/python3.*/site-packages 2>/dev/null | head -1)
[ -n "$site" ] && [ -e "$site/forage/__init__.py" ] && pass || fail "the Python module is not installed under $prefix/lib/python3.X/site-packages"
(cd "$work" && PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 -c "import forage; g = forage.Genome.random(5); print(forage.evaluate(g, directions=1, timer=1.0)['genome'] == g.hash)") >py.out 2>&1
grep -q True py.out && pass || fail "import forage from the prefix: $(tail -3 py.out)"
cd "$work" || exit 1
expect installed-config 0 "stored in" "$prefix/bin/forage" evolve --config "$prefix/share/forage/experiments/demo/default.toml" --population 6 --generations 1 --db s.db

# The man page renders, and names every command forage lists.
man -l "$prefix/share/man/man1/forage.1" >man.txt 2>man.err </dev/null && [ -s man.txt ] && pass || fail "the man page does not render: $(head -3 man.err)"
for command in $("$prefix/bin/forage" help | awk '/^Commands:/ {on = 1; next} on && /^  [a-z]/ {print $1}'); do
  grep -q "^       $command\$\|^       $command " man.txt && pass || fail "the man page does not describe '$command'"
done

# The man page is made from the help text: every option of every command is in it; the paths
# it names (examples, files, docs) are the installed ones.
for command in $("$prefix/bin/forage" help | awk '/^Commands:/ {on = 1; next} on && /^  [a-z]/ {print $1}'); do
  for option in $("$prefix/bin/forage" help "$command" | grep -o -- '--[a-z][a-z-]*' | sort -u); do
    grep -qF -- "$option" man.txt || { fail "the man page lacks $command $option"; continue 2; }
  done
  pass
done
grep -q "genome convert" man.txt && grep -q -- "--to TEXT:{text,binary}" man.txt && pass || fail "the man page lacks genome convert --to's values"
paths=$(grep -o "$prefix/[A-Za-z0-9_./-]*" "$prefix/share/man/man1/forage.1" | sort -u)
[ "$(wc -l <<<"$paths")" -ge 5 ] && pass || fail "the man page names too few installed paths: $paths"
for path in $paths; do
  [ -e "$path" ] && pass || fail "the man page names $path, which is not installed"
done
for doc in docs/bad-inputs.md docs/protocol.md docs/sql.md; do
  [ -e "$prefix/share/doc/forage/$doc" ] && pass || fail "not installed: share/doc/forage/$doc"
done

# Completion, as bash calls it.
complete_words() {  # complete_words WORD...: the completions of the last word
  PATH="$prefix/bin:$PATH" bash -c '
    source "$1"; shift
    COMP_WORDS=(forage "$@"); COMP_CWORD=$#
    _forage; printf "%s\n" "${COMPREPLY[@]}"' _ "$prefix/share/bash-completion/completions/forage" "$@"
}
complete_words ev | grep -qx evolve && pass || fail "no completion of 'ev': $(complete_words ev | head -3)"
complete_words genome r | grep -qx random && pass || fail "no completion of 'genome r'"
complete_words map --res | grep -qx -- --resolution && pass || fail "no completion of 'map --res'"
# After positionals and option values too, and the values an option or positional enumerates.
complete_words watch 1240 --o | grep -qx -- --out && pass || fail "no completion of 'watch 1240 --o'"
complete_words map --db s.db 5 --th | grep -qx -- --threads && pass || fail "no completion of 'map --db s.db 5 --th'"
complete_words --plugin x.so ev | grep -qx evolve && pass || fail "no completion after a global option's value"
[ "$(complete_words help "" | grep -cx 'evolve\|export\|genome')" = 3 ] && pass || fail "help <TAB> does not offer the commands: $(complete_words help "" | head -3)"
[ "$(complete_words help genome "" | grep -cx 'random\|convert')" = 2 ] && pass || fail "help genome <TAB> does not offer its subcommands"
[ "$(complete_words export "" | sort | tr '\n' ' ')" = "evaluations genomes history organisms phylogeny table " ] && pass || fail "export <TAB>: $(complete_words export "" | tr '\n' ' ')"
[ "$(complete_words genome convert g.genome --to "" | sort | tr '\n' ' ')" = "binary text " ] && pass || fail "--to <TAB>: $(complete_words genome convert g.genome --to "" | tr '\n' ' ')"
[ "$(complete_words export phylogeny --format "" | sort | tr '\n' ' ')" = "alife newick " ] && pass || fail "--format <TAB>: $(complete_words export phylogeny --format "" | tr '\n' ' ')"
[ "$(complete_words map 5 --ablation "" | sort | tr '\n' ' ')" = "decoy frozen zero " ] && pass || fail "--ablation <TAB>"
touch "$work/some.genome"
complete_words map "$work/so" | grep -qx "$work/some.genome" && pass || fail "a positional does not complete to files"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
