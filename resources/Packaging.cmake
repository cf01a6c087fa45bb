# CPack: `cpack -G DEB` in the build directory makes deltamatch_<version>_<arch>.deb of what
# `cmake --install` installs (the two programs, desktop file, icons, metainfo, MIME types, man pages;
# no tests or benchmarks). The version is that of project(); Depends comes from dpkg-shlibdeps.
set(CPACK_PACKAGE_NAME deltamatch)
set(CPACK_PACKAGE_VENDOR "DeltaMatch developers")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "dynamic pile test analysis by signal matching (Rausche 1970)")
# No double quotes in it: CPack writes the text into CPackConfig.cmake unescaped.
string(CONCAT CPACK_PACKAGE_DESCRIPTION
       "DeltaMatch finds the soil resistance along a pile (static shear and damping,\n"
       "and where they act) and the static capacity from the force and acceleration\n"
       "measured at the pile head under a hammer blow, following F. Rausche's 1970\n"
       "thesis, Soil Response from Dynamic Analysis and Measurements on Piles.\n"
       "It has a Qt/Qwt workstation (deltamatch) with traces, Delta curves,\n"
       "automatic and thesis-routine matching, a resistance editor, static load test\n"
       "correlation, a model doctor, projects and PDF reports, and a command-line\n"
       "program (deltamatch-cli) that runs the same analysis without a display.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "DeltaMatch developers <deltamatch@localhost.invalid>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The icon themes and MIME database the installed files plug into (their dpkg triggers update the caches).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "hicolor-icon-theme, shared-mime-info, desktop-file-utils")

include(CPack)
