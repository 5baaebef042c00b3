sl_add_cmocka_test(image test_image.c LIBS shading_core)
