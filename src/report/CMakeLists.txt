imutk_add_module(report
  SOURCES document.cpp format.cpp html.cpp markdown.cpp writer.cpp utc.cpp findings.cpp one_line_text.cpp
          placement_figures.cpp placement_document.cpp prediction_section.cpp map_section.cpp
  DEPENDS imutk::core imutk::stats imutk::figure imutk::sim nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS Boost::headers)
