# The chapter's claims (claims.h): each computable statement of the
# chapter, with the accuracy it is checked to, for `frenetkit verify`. A
# static library of the command line, not installed.
file(GLOB FK_CLAIMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(frenetkit_claims STATIC ${FK_CLAIMS_SOURCES})
target_include_directories(frenetkit_claims PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(frenetkit_claims PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_claims PUBLIC frenetkit)
