# Installing and packaging: `cmake --install build --prefix P` and `cpack -G DEB` (README "Install").
# The layout: P/bin/{hdcg,hdcg-workbench}; P/share/hdcg/{schemas,corpus} (found at run time beside the
# executable, corpus/formats.h assets_dir()); P/share/doc/hdcg (the documentation, read by the workbench's
# guide); man pages generated from the binaries' own --help; the desktop entry and its icon.
set(HDCG_DATA_DEST ${CMAKE_INSTALL_DATADIR}/hdcg)
set(HDCG_DOC_DEST ${CMAKE_INSTALL_DATADIR}/doc/hdcg)

install(TARGETS hdcg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets/schemas assets/corpus DESTINATION ${HDCG_DATA_DEST})
install(FILES README.md cmake/copyright DESTINATION ${HDCG_DOC_DEST})
install(DIRECTORY docs/ DESTINATION ${HDCG_DOC_DEST})
if(HDCG_GUI)
  install(TARGETS hdcg-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES assets/desktop/hdcg-workbench.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES assets/desktop/hdcg-workbench.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()

# Man pages, from each binary's --help (help2man; scripts/man-page.sh), gzipped as Debian installs them.
# Not under the sanitizers (their binaries are for the tests only).
find_program(HELP2MAN help2man)
if(HELP2MAN AND NOT HDCG_SANITIZE AND NOT HDCG_TSAN AND NOT HDCG_FUZZ)
  set(man_pages "")
  set(man_bins hdcg)
  set(man_what_hdcg "ground natural-language instructions with G3, DCG and the Hierarchical DCG")
  if(HDCG_GUI)
    list(APPEND man_bins hdcg-workbench)
    set(man_what_hdcg-workbench "annotate instructions, train DCG and HDCG grounding models and inspect them")
  endif()
  foreach(bin IN LISTS man_bins)
    set(page ${CMAKE_BINARY_DIR}/man/${bin}.1)
    add_custom_command(OUTPUT ${page}.gz
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
      COMMAND ${CMAKE_SOURCE_DIR}/scripts/man-page.sh $<TARGET_FILE:${bin}> ${bin} ${PROJECT_VERSION} "${man_what_${bin}}" ${page}
      COMMAND gzip -9nf ${page}
      DEPENDS ${bin} ${CMAKE_SOURCE_DIR}/scripts/man-page.sh
      COMMENT "Man page of ${bin} (help2man)" VERBATIM)
    list(APPEND man_pages ${page}.gz)
  endforeach()
  add_custom_target(man ALL DEPENDS ${man_pages})
  install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
elseif(NOT HELP2MAN)
  message(WARNING "help2man not found (scripts/deps.sh installs it): the man pages are not built or installed")
endif()

# The .deb: its run-time Depends are the packages scripts/packages.txt marks "run" (data, fonts, the Mesa
# drivers) and the shared libraries' packages, which dpkg-shlibdeps finds.
file(STRINGS ${CMAKE_SOURCE_DIR}/scripts/packages.txt package_lines)
set(run_packages "")
foreach(line IN LISTS package_lines)
  string(REGEX REPLACE "#.*" "" line "${line}")
  string(REGEX MATCHALL "[^ \t]+" words "${line}")
  list(LENGTH words n)
  if(n GREATER 1)
    list(GET words 0 name)
    list(SUBLIST words 1 -1 roles)
    if("run" IN_LIST roles)
      list(APPEND run_packages ${name})
    endif()
  endif()
endforeach()
list(JOIN run_packages ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hdcg)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "HDCG Workbench developers")
set(CPACK_PACKAGE_CONTACT "HDCG Workbench developers <hdcg-workbench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "ground natural-language instructions with G3, DCG and the Hierarchical DCG")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "A workbench for grounding robot instructions (“go to the kitchen that is down the hall”) to the symbols of a world model with the three probabilistic graphical models of Chung, Propp, Walter and Howard: G3, the Distributed Correspondence Graph and the Hierarchical DCG.\n hdcg trains, infers, evaluates, converts H2SL corpora and reproduces the paper's experiments headless; hdcg-workbench annotates instructions on world maps, trains models in the background and shows DCG and HDCG side by side.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://localhost/hdcg-workbench")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
include(CPack)
