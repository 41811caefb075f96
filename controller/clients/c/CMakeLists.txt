# rowguide-c-client: the protocol in plain C99, rowguide behind its C ABI.
add_executable(rowguide-c-client rowguide_c_client.c)
rowguide_target_settings(rowguide-c-client)
target_link_libraries(rowguide-c-client PRIVATE rowguide_shared)
