<settings><!-- x --><meshes><mesh>a.obj</mesh></meshes><FPS>
 60 </FPS></settings>