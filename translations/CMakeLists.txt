# capek_cs.ts and capek_en.ts are kept in the repository (refresh them with translations/update.sh);
# the build compiles them to .qm with lrelease and embeds them as :/i18n/*.qm.
set(_ts ${CMAKE_CURRENT_SOURCE_DIR}/capek_cs.ts ${CMAKE_CURRENT_SOURCE_DIR}/capek_en.ts)
set_source_files_properties(${_ts} PROPERTIES OUTPUT_LOCATION ${CMAKE_CURRENT_BINARY_DIR})
qt5_add_translation(_qm ${_ts})
capek_embed_qt_resources(capek_translations capek_translations /i18n capek_cs.qm capek_en.qm)
