<?xml version="1.0"?>
<project><playback><frameRate value=" 24.5 "/></playback></project>
