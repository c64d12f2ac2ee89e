# Read by cpack: the package version of the build being packed, VERSION+gitCOUNT.REVISION.
file(READ "@VKPHONG_PACKAGE_VERSION_FILE@" CPACK_DEBIAN_PACKAGE_VERSION)
