# bash completion for forage: the commands and each command's options, read from forage's own
# help (forage help, forage help COMMAND), so that it never falls behind the program.
_forage() {
  local cur=${COMP_WORDS[COMP_CWORD]}
  local words=() i
  for ((i = 1; i < COMP_CWORD; ++i)); do
    [[ ${COMP_WORDS[i]} == -* ]] && break
    words+=("${COMP_WORDS[i]}")
  done
  if [ ${#words[@]} -eq 0 ]; then
    COMPREPLY=($(compgen -W "$(forage help 2>/dev/null | awk '/^Commands:/ {on = 1; next} on && /^  [a-z]/ {print $1}') help" -- "$cur"))
    return
  fi
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(forage help "${words[@]}" 2>/dev/null | grep -o -- '--[a-z][a-z-]*' | sort -u)" -- "$cur"))
    return
  fi
  local subcommands
  subcommands=$(forage help "${words[@]}" 2>/dev/null | awk '/^Subcommands:/ {on = 1; next} on && /^  [a-z]/ {print $1}')
  if [ -n "$subcommands" ]; then
    COMPREPLY=($(compgen -W "$subcommands" -- "$cur"))
  else
    COMPREPLY=($(compgen -f -- "$cur"))
  fi
}
complete -o filenames -F _forage forage
