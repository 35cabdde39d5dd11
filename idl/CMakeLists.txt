# fastddsgen runs at build time; its output lives only in the build tree.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(RP_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/rigorpush.idl)
set(RP_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(RP_IDL_SOURCES
  ${RP_IDL_OUT}/rigorpush.cxx
  ${RP_IDL_OUT}/rigorpushPubSubTypes.cxx)
set(RP_IDL_HEADERS
  ${RP_IDL_OUT}/rigorpush.h
  ${RP_IDL_OUT}/rigorpushPubSubTypes.h)

add_custom_command(
  OUTPUT ${RP_IDL_SOURCES} ${RP_IDL_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RP_IDL_OUT}
  COMMAND ${FASTDDSGEN} -replace -d ${RP_IDL_OUT} ${RP_IDL_FILES}
  DEPENDS ${RP_IDL_FILES}
  COMMENT "fastddsgen rigorpush.idl"
  VERBATIM)

add_library(rp_idl STATIC ${RP_IDL_SOURCES} ${RP_IDL_HEADERS})
target_include_directories(rp_idl SYSTEM PUBLIC ${RP_IDL_OUT})
target_link_libraries(rp_idl PUBLIC fastrtps fastcdr)
target_compile_features(rp_idl PUBLIC cxx_std_20)
set_target_properties(rp_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
