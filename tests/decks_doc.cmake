# docs/decks.md shows exactly what `talus defaults` prints (regenerate: see its header).
execute_process(COMMAND ${TALUS} defaults RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "talus defaults failed (${rc})")
endif()
file(READ ${DOC} doc)
string(FIND "${doc}" "${out}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "docs/decks.md is out of date: regenerate it from `talus defaults` "
                      "(head -6 docs/decks.md; talus defaults; echo '```')")
endif()
