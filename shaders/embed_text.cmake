# cmake -DIN=file -DOUT=header -DVAR=name -P embed_text.cmake: the file's text as a C++ raw string literal.
file(READ ${IN} text)
file(WRITE ${OUT} "// generated from ${IN}; do not edit\n#pragma once\nstatic const char ${VAR}[] = R\"rtr_embed(${text})rtr_embed\";\n")
