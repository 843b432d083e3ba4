# The one version of Capek (issue 17): what `--version` prints, Help → About shows, every meta.json
# records and the Debian package is called. Fixed at configure time, in CAPEK_VERSION:
#   - VERSION (the top file) holds the release number X.Y.Z being worked towards; without git it
#     is the version;
#   - in a git checkout whose HEAD is the tag vX.Y.Z (and clean) it is X.Y.Z as well;
#   - any other commit is a snapshot on the way to it: X.Y.Z~gitYYYYMMDDhhmmss.HASH, the commit's
#     time (UTC) and short hash, with .dirty when the tree had uncommitted changes at configure time.
# Every form starts with a digit and sorts as Debian compares versions: a snapshot below the
# release X.Y.Z it leads to (so installing the release over it is an upgrade), a later commit above
# an earlier one, to the second. HEAD, the branch's ref, packed-refs and the tags are configure
# dependencies, so a commit, a checkout or a new tag re-runs cmake at the next build; edits after
# configuring do not (a `.dirty` is as of the last configure). After a release, VERSION is raised.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../VERSION" _capek_release LIMIT_COUNT 1)
string(STRIP "${_capek_release}" CAPEK_RELEASE_VERSION)
if(NOT CAPEK_RELEASE_VERSION MATCHES "^[0-9]+\\.[0-9]+\\.[0-9]+$")
  message(FATAL_ERROR "VERSION: expected X.Y.Z (digits), got '${CAPEK_RELEASE_VERSION}'")
endif()

function(capek_git_version source_dir out_version)
  set(${out_version} "${CAPEK_RELEASE_VERSION}" PARENT_SCOPE)
  find_package(Git QUIET)
  if(NOT GIT_FOUND)
    return()
  endif()
  macro(_capek_git out)
    execute_process(COMMAND "${GIT_EXECUTABLE}" ${ARGN} WORKING_DIRECTORY "${source_dir}"
                    OUTPUT_VARIABLE ${out} RESULT_VARIABLE _rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  endmacro()
  _capek_git(_top rev-parse --show-toplevel)
  if(NOT _rc EQUAL 0)
    return()  # a source tarball, not a checkout: VERSION alone
  endif()
  get_filename_component(_top "${_top}" REALPATH)
  get_filename_component(_src "${source_dir}" REALPATH)
  if(NOT _top STREQUAL _src)
    return()  # unpacked inside some other repository: its commits are not ours
  endif()
  # Re-configure when HEAD moves: HEAD itself (a checkout), the branch's ref (a commit) and
  # packed-refs (a ref packed by git gc). Worktrees keep HEAD apart from the refs, hence --git-path.
  _capek_git(_ref rev-parse --symbolic-full-name HEAD)
  set(_watch)
  foreach(_p HEAD packed-refs refs/tags ${_ref})
    _capek_git(_file rev-parse --path-format=absolute --git-path ${_p})
    if(_rc EQUAL 0 AND EXISTS "${_file}")
      list(APPEND _watch "${_file}")
    endif()
  endforeach()
  set_property(DIRECTORY "${source_dir}" APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_watch})

  _capek_git(_describe describe --tags --match "v[0-9]*" --dirty --always --abbrev=7)
  if(NOT _rc EQUAL 0)
    return()  # a repository without a commit yet
  endif()
  _capek_git(_rfc2822 log -1 --format=%cD HEAD)
  set(CAPEK_VERSION_DATE "${_rfc2822}" PARENT_SCOPE)  # the commit's date, for the Debian changelog
  _capek_git(_day log -1 --format=%cs HEAD)
  set(CAPEK_VERSION_DAY "${_day}" PARENT_SCOPE)  # and for the man pages
  if(_describe STREQUAL "v${CAPEK_RELEASE_VERSION}")
    return()  # the release itself, clean
  endif()
  _capek_git(_hash rev-parse --short=7 HEAD)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env TZ=UTC "${GIT_EXECUTABLE}" log -1 --format=%cd
                          --date=format-local:%Y%m%d%H%M%S HEAD
                  WORKING_DIRECTORY "${source_dir}" OUTPUT_VARIABLE _time ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(_v "${CAPEK_RELEASE_VERSION}~git${_time}.${_hash}")
  if(_describe MATCHES "-dirty$")
    string(APPEND _v ".dirty")
  endif()
  set(${out_version} "${_v}" PARENT_SCOPE)
endfunction()

if(NOT DEFINED CAPEK_VERSION_OVERRIDE OR CAPEK_VERSION_OVERRIDE STREQUAL "")
  capek_git_version("${CMAKE_CURRENT_LIST_DIR}/.." CAPEK_VERSION)
else()
  set(CAPEK_VERSION "${CAPEK_VERSION_OVERRIDE}")  # a packager's own, e.g. 0.1.0-1
endif()
if(NOT CAPEK_VERSION MATCHES "^[0-9][A-Za-z0-9.+~-]*$")
  message(FATAL_ERROR "CAPEK_VERSION '${CAPEK_VERSION}' is not a Debian version (a digit first, then A-Za-z0-9.+~-)")
endif()
if(NOT CAPEK_VERSION_DAY)
  string(TIMESTAMP CAPEK_VERSION_DAY "%Y-%m-%d" UTC)  # no commit: the day of the configure
endif()
message(STATUS "Capek version ${CAPEK_VERSION}")
