<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="CrossVolOFFReader" class="vtkCrossVolOFFReader" label="CrossVol OFF Reader">
      <Documentation short_help="Reads OFF surfaces.">Reads an OFF (Object File Format) surface into polygonal data.</Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The OFF file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="OFF surface (CrossVol)"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="CrossVolAnchorReader" class="vtkCrossVolAnchorReader" label="CrossVol Anchor Reader">
      <Documentation short_help="Reads anchors (id,x,y,z CSV).">Reads CrossVol anchors from a CSV file with the header id,x,y,z; the output has point data AnchorId.</Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The anchors CSV file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="anchors.csv" file_description="CrossVol anchors"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
