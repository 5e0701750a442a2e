# cmake -DIN=page.html -DOUT=view_page.cpp -P embed_page.cmake: the page as a C++ string,
# so gs-view serves what it was built with from wherever it is installed.
file(READ ${IN} page)
string(FIND "${page}" ")GSVIEWPAGE\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw string's delimiter")
endif()
file(WRITE ${OUT} "// Generated from ${IN} by view/embed_page.cmake.\nnamespace gs::view {\nextern const char* const kPage;\nconst char* const kPage = R\"GSVIEWPAGE(${page})GSVIEWPAGE\";\n}  // namespace gs::view\n")
