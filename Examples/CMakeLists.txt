# The examples: short programs to copy (Cxx/, Python/), and the walkthrough,
# an application of its own (Walkthrough/).
add_subdirectory(Walkthrough)
install(DIRECTORY Python/ DESTINATION "${CMAKE_INSTALL_DATADIR}/physcam/Examples/Python"
  FILES_MATCHING PATTERN "*.py")
install(DIRECTORY Cxx/ DESTINATION "${CMAKE_INSTALL_DATADIR}/physcam/Examples/Cxx")
