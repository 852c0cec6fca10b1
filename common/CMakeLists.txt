add_library(afsmc_common STATIC evidence.cpp evidence_text.cpp text_format.cpp evidence_json.cpp paper_item.cpp text.cpp file_io.cpp json_input.cpp shard.cpp progress.cpp process_pool.cpp)
target_link_libraries(afsmc_common PUBLIC afsmc_headers)
