vawt_test(post unit SOURCES unit_post.cpp DEPS vawt::post)
