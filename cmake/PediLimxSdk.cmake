# The Tron1 SDK binding (src/hw/tron1/sdk, docs/hardware.md): built as pedipulation::tron1_sdk
# when PEDI_WITH_LIMXSDK is ON and limxsdk-lowlevel (headers limxsdk/pointfoot.h and the prebuilt
# liblimxsdk_lowlevel) is found, under LIMXSDK_ROOT or the usual prefixes; skipped with a message
# otherwise. The rest of the adapter (pedi::hw::tron1 in pedipulation) never needs the SDK.
set(LIMXSDK_ROOT "" CACHE PATH "Where limxsdk-lowlevel is (its include/ and lib/ folders)")
if(PEDI_WITH_LIMXSDK)
  find_path(LIMXSDK_INCLUDE_DIR limxsdk/pointfoot.h
    HINTS ${LIMXSDK_ROOT} ENV LIMXSDK_ROOT PATH_SUFFIXES include)
  find_library(LIMXSDK_LIBRARY NAMES limxsdk_lowlevel
    HINTS ${LIMXSDK_ROOT} ENV LIMXSDK_ROOT
    PATH_SUFFIXES lib lib/${CMAKE_SYSTEM_PROCESSOR})
  if(LIMXSDK_INCLUDE_DIR AND LIMXSDK_LIBRARY)
    file(GLOB PEDI_LIMXSDK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/hw/tron1/sdk/*.cpp)
    add_library(pedipulation_tron1_sdk SHARED ${PEDI_LIMXSDK_SOURCES})
    add_library(pedipulation::tron1_sdk ALIAS pedipulation_tron1_sdk)
    target_include_directories(pedipulation_tron1_sdk SYSTEM PRIVATE ${LIMXSDK_INCLUDE_DIR})
    target_link_libraries(pedipulation_tron1_sdk PUBLIC pedipulation PRIVATE ${LIMXSDK_LIBRARY}
                                                        Threads::Threads)
    message(STATUS "pedipulation: limxsdk-lowlevel found (${LIMXSDK_LIBRARY}), building pedipulation::tron1_sdk")
  else()
    message(STATUS "pedipulation: limxsdk-lowlevel not found (set LIMXSDK_ROOT), skipping the Tron1 SDK binding; the adapter (pedi::hw::tron1) is built without it")
  endif()
else()
  message(STATUS "pedipulation: PEDI_WITH_LIMXSDK is OFF, skipping the Tron1 SDK binding")
endif()
