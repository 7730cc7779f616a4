# cmake -P script: writes mint(1) from `mint help` (the commands, built in and of the plugin
# packages), so the man page lists what the installed mint does and never goes out of step.
#   cmake -DMINT=<mint> -DVERSION=<x.y.z> -DOUT=<mint.1> -P man_page.cmake
cmake_policy(SET CMP0007 NEW)  # a list keeps its empty lines
execute_process(COMMAND "${MINT}" help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mint help failed (${rc})")
endif()

# roff: a backslash, a minus, and a line starting with a dot or an apostrophe must be escaped.
function(roff text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "^([.'])" "\\\\&\\1" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

string(REPLACE "\n" ";" lines "${help}")
list(GET lines 0 summary)
string(REGEX REPLACE "^mint: " "" summary "${summary}")
roff("${summary}" summary)
set(section "")
set(builtin "")
set(packages "")
foreach(line IN LISTS lines)
  if(line MATCHES "^built-in commands:")
    set(section builtin)
  elseif(line MATCHES "^commands of plugin packages:")
    set(section packages)
  elseif(line MATCHES "^  ([a-z0-9-]+) +(.*)$")
    set(name "${CMAKE_MATCH_1}")
    set(what "${CMAKE_MATCH_2}")
    # An extension's line ends with [package: program]: the package stays, the build's path goes.
    string(REGEX REPLACE "  \\[([^:]+): [^]]*\\]$" " (package \\1)" what "${what}")
    roff("${name}" name)
    roff("${what}" what)
    string(APPEND ${section} ".TP\n.B mint ${name}\n${what}\n")
  endif()
endforeach()

string(TIMESTAMP today "%Y-%m-%d" UTC)
set(page ".TH MINT 1 \"${today}\" \"mint ${VERSION}\" \"User Commands\"
.SH NAME
mint \\- ${summary}
.SH SYNOPSIS
.B mint
.I COMMAND
.RI [ ARGS ...]
.br
.B mint help
.RI [ COMMAND ]
.SH DESCRIPTION
mint closes the loop between an industrial robot (a KUKA over RSI) and the measuring modules of
its end\\-effector: it loads plugins (robot interfaces, modules, sensors, filters, estimators,
compensators), reads one YAML configuration and runs a fixed\\-period cycle.
.B mint help COMMAND
shows a command's options.
.SH COMMANDS
${builtin}")
if(packages)
  string(APPEND page ".SH COMMANDS OF PLUGIN PACKAGES\n${packages}")
endif()
string(APPEND page ".SH EXIT STATUS
.TP
.B 0
success
.TP
.B 1
the run or tool failed
.TP
.B 2
the configuration or a plugin could not be loaded, or the command line is wrong
.TP
.B 3
.B mint run:
a module was in fault on more than half of its ticks;
.B mint status:
not running
.SH FILES
.TP
.I /etc/mint/INSTANCE.yaml
the configuration of the service instance mint@INSTANCE
.TP
.I /var/lib/mint/INSTANCE/
its run folders (run.csv, summary.json, config.yaml, status.json), the newest as latest
.TP
.I /run/mint/INSTANCE/status.json
what
.B mint status INSTANCE
reads
.TP
.I /usr/share/mint/configs/
example configurations and patterns
.SH SEE ALSO
.BR systemctl (1),
.BR journalctl (1);
/usr/share/doc/mint/docs/deployment.md (the cell PC, the service),
/usr/share/doc/mint/docs/configuration.md (every key),
/usr/share/doc/mint/docs/rsi.md (KUKA RSI).
")
file(WRITE "${OUT}" "${page}")
