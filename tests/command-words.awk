# command-words.awk — prints the words in command position of a shell script (with -v makefile=1, of
# a Makefile's recipe lines), one a line, for tests/check-commands. A small scanner keeps, across lines,
# whether it is inside quotes, $( ), ( ), $(( )), an array or a here-document: what quotes and
# here-documents hold is data, not commands. Frames: N the file, S '...', D "...", C $( ), P ( ),
# A $(( )) or (( )), R an array's words.
BEGIN {
  SEP = "\001"; LABEL = "\002"; Q = "\005"; depth = 0; frame[0] = "N" # Q: quoted or escaped text
  split("xvfb-run timeout nice env exec sudo command time nohup stdbuf", w); for (k in w) wrappers[w[k]]
  split("if then else elif do while until ! { } case in for select function", w); for (k in w) keywords[w[k]]
}

heredoc != "" { if ($0 ~ "^[ \t]*" heredoc "[ \t]*$") heredoc = ""; next }

{
  line = $0
  if (makefile == 1) {
    if (line !~ /^\t/) { continued = 0; next }
    sub(/^\t[@+-]*/, "\t", line)
    gsub(/\$\$/, "\003", line); gsub(/\$(\([^()]*\)|\{[^{}]*\}|.)/, "MAKEVAR", line); gsub(/\003/, "$", line)
  }
  # A line that goes on a command (after a backslash, inside quotes) adds arguments, not a command.
  was_continued = continued
  out = continued ? "" : SEP
  pending = ""
  n = length(line)
  for (i = 1; i <= n; i++) {
    c = substr(line, i, 1); f = frame[depth]
    if (f == "S") { if (c == "\047") depth--; continue }
    if (f == "A") { if (c == "(") ++parens; else if (c == ")" && --parens == 0) depth--; continue }
    if (c == "\\") { i++; if (f != "D") out = out Q; continue }
    if (f == "D") {
      if (c == "\"") depth--
      else if (substr(line, i, 2) == "$(" && substr(line, i, 3) != "$((") { frame[++depth] = "C"; out = out SEP; i++ }
      continue
    }
    if (f == "R") {
      if (c == ")") depth--; else if (c == "\047") frame[++depth] = "S"; else if (c == "\"") frame[++depth] = "D"
      continue
    }
    if (c == "\047") { frame[++depth] = "S"; out = out Q; continue }
    if (c == "\"") { frame[++depth] = "D"; out = out Q; continue }
    if (c == "#" && (i == 1 || substr(line, i - 1, 1) ~ /[ \t;|&(]/)) break
    if (substr(line, i, 3) == "$((") { frame[++depth] = "A"; parens = 2; i += 2; out = out Q; continue }
    if (substr(line, i, 2) == "((") { frame[++depth] = "A"; parens = 2; i++; continue }
    if (substr(line, i, 2) == "$(") { frame[++depth] = "C"; out = out SEP; i++; continue }
    if (c == "(" && substr(line, i - 1, 1) == "=") { frame[++depth] = "R"; out = out Q; continue }
    if (c == "(") { frame[++depth] = "P"; out = out SEP; continue }
    if (c == ")") { if (f == "C" || f == "P") { depth--; out = out SEP } else out = out LABEL; continue }
    if (c == "`" || c == ";" || c == "|" || c == "&") { out = out SEP; continue }
    if (substr(line, i, 3) == "<<<") { out = out " "; i += 2; continue }
    if (substr(line, i, 2) == "<<") {
      rest = substr(line, i + 2); sub(/^-?[ \t]*/, "", rest)
      if (match(rest, /^[\047"]?[A-Za-z_][A-Za-z0-9_]*/)) { pending = substr(rest, RSTART, RLENGTH); gsub(/[\047"]/, "", pending) }
      out = out " "; i++; continue
    }
    out = out c
  }
  continued = (frame[depth] != "N" && frame[depth] != "C" && frame[depth] != "P") || line ~ /\\$/
  if (pending != "") heredoc = pending

  nseg = split(out, seg, SEP)
  for (s = was_continued ? 2 : 1; s <= nseg; s++) {
    # "walk|jog)" is a case label, not a command.
    if (index(seg[s], LABEL)) { sub(/^.*\002/, "", seg[s]) }
    m = split(seg[s], word, /[ \t]+/); skip = 0
    for (k = 1; k <= m; k++) {
      x = word[k]
      if (x == "for" || x == "select") break # the loop variable and its words
      if (x == "" || x in keywords || x ~ /^[A-Za-z_][A-Za-z0-9_]*\+?=/) continue
      if (x == "command" && (word[k + 1] == "-v" || word[k + 1] == "-V")) break # asks, does not call
      if (x in wrappers) { skip = 1; continue }
      if (skip && (x ~ /^-/ || x ~ /^[0-9.]+[smh]?$/ || x == Q)) { if (x == "-u" || x == "-s") k++; continue }
      if (x ~ /^([A-Za-z]|\/(usr\/)?s?bin\/)[A-Za-z0-9._+-]*$/ && x != "MAKEVAR") print x
      break
    }
  }
}
