vawt_module(geometry SOURCES blade_path.cpp detail/cubic_spline.cpp detail/parametric_path.cpp
            DEPS vawt::core)
