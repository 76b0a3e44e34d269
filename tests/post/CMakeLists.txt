vawt_test(post unit SOURCES unit_post.cpp DEPS vawt::post)
vawt_test(post verification SOURCES verification_fatigue.cpp DEPS vawt::post)
