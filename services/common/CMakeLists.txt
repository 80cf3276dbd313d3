# What every service's main shares (start-up, shutdown, exit statuses) and the SIGUSR1/SIGUSR2
# operator signals of mato-mpc and mato-sim; not a library of computation, so not in common/.
add_library(mato_service_support STATIC service_main.cpp user_signals.cpp)
target_compile_options(mato_service_support PRIVATE ${MATO_WARNINGS})
target_include_directories(mato_service_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mato_service_support PUBLIC mato::core mato::dds CLI11::CLI11)
