# cmake -DFOONKB=<foonkb> -DHELPERS=<plan,ingest,...> -DVERSION=<x.y.z> -DOUT_DIR=<dir> -P CliDocs.cmake
# Writes <dir>/foonkb.bash (bash completion) and <dir>/foonkb.1 (man page) from the command
# definitions themselves: each executable prints its CLI11 commands and options as JSON when
# FOONKB_DESCRIBE_COMMANDS is set (app/cli/command_line.cpp), foonkb its own and each helper
# foonkb-<name> the one command it runs.
cmake_minimum_required(VERSION 3.19)  # string(JSON)

# The indices of the JSON array at `json`'s members `ARGN` (none: `json` itself), in `out`; empty for
# an empty array, where foreach(RANGE) would count down from -1.
function(json_indices out json)
  string(JSON count LENGTH "${json}" ${ARGN})
  set(indices "")
  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      list(APPEND indices ${i})
    endforeach()
  endif()
  set(${out} "${indices}" PARENT_SCOPE)
endfunction()

function(describe executable out)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env FOONKB_DESCRIBE_COMMANDS=1 ${executable}
                  OUTPUT_VARIABLE json RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${executable} did not describe its commands (exit ${result})")
  endif()
  set(${out} "${json}" PARENT_SCOPE)
endfunction()

# The JSON of the command `name`: the helper's own definition for a helper, else foonkb's.
string(REPLACE "," ";" HELPERS "${HELPERS}")
get_filename_component(folder ${FOONKB} DIRECTORY)
describe(${FOONKB} top)
json_indices(command_indices "${top}" commands)
set(commands "")
foreach(i IN LISTS command_indices)
  string(JSON name GET "${top}" commands ${i} name)
  list(APPEND commands ${name})
  if(name IN_LIST HELPERS)
    describe(${folder}/foonkb-${name} helper)
    string(JSON command_json GET "${helper}" commands 0)
  else()
    string(JSON command_json GET "${top}" commands ${i})
  endif()
  set(command_${name} "${command_json}")
endforeach()

# The options of an app JSON: long names of the non-positional ones (for completion) and man text.
function(option_words app out)
  set(words "")
  json_indices(indices "${app}" options)
  foreach(i IN LISTS indices)
    string(JSON positional GET "${app}" options ${i} positional)
    if(NOT positional)
      string(JSON first GET "${app}" options ${i} names 0)
      list(APPEND words ${first})
    endif()
  endforeach()
  set(${out} "${words}" PARENT_SCOPE)
endfunction()

function(subcommand_words app out)
  set(words "")
  json_indices(indices "${app}" commands)
  foreach(i IN LISTS indices)
    string(JSON name GET "${app}" commands ${i} name)
    list(APPEND words ${name})
  endforeach()
  set(${out} "${words}" PARENT_SCOPE)
endfunction()

# The bash `case "$prev"` arms that complete an option's value: the choices a check lists
# ("TEXT:{dot,graphml}"), else nothing, which leaves bash to complete file names (-o default).
function(value_cases app out)
  set(text "")
  set(free "")
  json_indices(indices "${app}" options)
  foreach(i IN LISTS indices)
    string(JSON positional GET "${app}" options ${i} positional)
    string(JSON value GET "${app}" options ${i} value)
    if(positional OR value STREQUAL "")
      continue()
    endif()
    string(JSON first GET "${app}" options ${i} names 0)
    if(value MATCHES "{([^}]*)}")
      string(REPLACE "," " " choices "${CMAKE_MATCH_1}")
      string(APPEND text "        ${first}) words=\"${choices}\" ;;\n")
    else()
      list(APPEND free ${first})
    endif()
  endforeach()
  if(free)
    list(JOIN free "|" free)
    string(APPEND text "        ${free}) words=\"\" ;;\n")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# man text: '\' and '-' escaped, a line never starting with '.' or "'".
function(roff text out)
  string(REPLACE "\\" "\\\\" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(man_options app out)
  set(text "")
  json_indices(indices "${app}" options)
  foreach(i IN LISTS indices)
    string(JSON names GET "${app}" options ${i} names)
    json_indices(name_indices "${names}")
    set(spelled "")
    foreach(n IN LISTS name_indices)
      string(JSON each GET "${names}" ${n})
      list(APPEND spelled "${each}")
    endforeach()
    list(JOIN spelled ", " spelled)
    string(JSON value GET "${app}" options ${i} value)
    string(JSON description GET "${app}" options ${i} description)
    roff("${spelled}" spelled)
    roff("${description}" description)
    if(value STREQUAL "")
      string(APPEND text ".TP\n.B ${spelled}\n${description}\n")
    else()
      string(APPEND text ".TP\n.BI \"${spelled} \" ${value}\n${description}\n")
    endif()
  endforeach()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Bash completion: the command is the first word that is no option (or value of --db, --wait);
# its options and subcommands complete, and after an option that takes a value, the value's choices;
# anything else falls back to file names.
option_words("${top}" global_words)
list(JOIN commands " " command_list)
list(JOIN global_words " " global_list)
set(bash "# bash completion for foonkb, generated at build time from its command definitions (app/cli).
# source build/app/cli/foonkb.bash, or install it as /etc/bash_completion.d/foonkb.
_foonkb() {
  local cur=\"\${COMP_WORDS[COMP_CWORD]}\" prev=\"\${COMP_WORDS[COMP_CWORD-1]}\" command=\"\" i
  for ((i = 1; i < COMP_CWORD; i++)); do
    case \"\${COMP_WORDS[i]}\" in
      --db|--wait) ((i++)) ;;
      -*) ;;
      *) command=\"\${COMP_WORDS[i]}\"; break ;;
    esac
  done
  local words
  case \"$prev\" in
    --db|--wait) COMPREPLY=(); return ;;
  esac
  case \"$command\" in
    \"\") words=\"${command_list} ${global_list}\" ;;
")
foreach(name IN LISTS commands)
  option_words("${command_${name}}" words)
  subcommand_words("${command_${name}}" subwords)
  list(APPEND words ${subwords})
  list(JOIN words " " word_list)
  value_cases("${command_${name}}" cases)
  if(cases STREQUAL "")
    string(APPEND bash "    ${name}) words=\"${word_list} --db\" ;;\n")
  else()
    string(APPEND bash "    ${name}) words=\"${word_list} --db\"\n      case \"$prev\" in\n${cases}      esac ;;\n")
  endif()
endforeach()
string(APPEND bash "  esac
  # No word matching (a value without choices: words is empty) is no failure: bash then completes
  # file names (-o default); the function's status is compgen's unless it says 0.
  COMPREPLY=($(compgen -W \"$words\" -- \"$cur\"))
  return 0
}
complete -o default -F _foonkb foonkb
")
file(WRITE ${OUT_DIR}/foonkb.bash "${bash}")

# The man page.
string(JSON description GET "${top}" description)
string(REGEX REPLACE "^foonkb: " "" description "${description}")
roff("foonkb - ${description}" description)
man_options("${top}" global_text)
set(man ".TH FOONKB 1 \"\" \"foonkb ${VERSION}\" \"User Commands\"
.\\\" Generated at build time from the command definitions (app/cli, cmake/CliDocs.cmake).
.SH NAME
${description}
.SH SYNOPSIS
.B foonkb
[\\fB\\-\\-db\\fR \\fIPATH\\fR] [\\fB\\-\\-wait\\fR \\fISECONDS\\fR] \\fICOMMAND\\fR [\\fIOPTIONS\\fR]
.SH DESCRIPTION
The database is \\fB\\-\\-db\\fR (before or after the command), else \\fB$FOONKB_DB\\fR, else
\\fIfoonkb.db\\fR in the working directory. Every command has \\fB\\-\\-help\\fR.
.SH GLOBAL OPTIONS
${global_text}.SH COMMANDS
")
foreach(name IN LISTS commands)
  string(JSON summary GET "${command_${name}}" description)
  roff("${summary}" summary)
  man_options("${command_${name}}" command_text)
  string(APPEND man ".SS ${name}\n${summary}\n${command_text}")
  subcommand_words("${command_${name}}" subwords)
  foreach(sub IN LISTS subwords)
    string(JSON sub_json GET "${command_${name}}" commands)
    json_indices(sub_indices "${sub_json}")
    foreach(s IN LISTS sub_indices)
      string(JSON sub_name GET "${sub_json}" ${s} name)
      if(sub_name STREQUAL sub)
        string(JSON sub_app GET "${sub_json}" ${s})
        string(JSON sub_summary GET "${sub_app}" description)
        roff("${sub_summary}" sub_summary)
        man_options("${sub_app}" sub_text)
        string(APPEND man ".TP\n.B ${name} ${sub}\n${sub_summary}\n.RS\n${sub_text}.RE\n")
      endif()
    endforeach()
  endforeach()
endforeach()
string(APPEND man ".SH EXIT STATUS
0 ok, 1 usage, 2 bad input (the message names the file, line or JSON path), 3 not found (a missing
file, recipe, goal or database), 4 failed, 5 not built (the browser viewer of a build without its npm
packages).
.SH SEE ALSO
README.md and docs/ in the source tree.
")
file(WRITE ${OUT_DIR}/foonkb.1 "${man}")
