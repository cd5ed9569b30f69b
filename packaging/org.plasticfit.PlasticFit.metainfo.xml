<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.plasticfit.PlasticFit</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>AGPL-3.0-or-later</project_license>
  <name>PlasticFit</name>
  <summary>Personalised anatomy meshes from MRI and CT scans</summary>
  <description>
    <p>
      PlasticFit builds a patient's anatomy from a scan: open an MRI or CT (NIfTI or DICOM),
      mark sparse points on an organ's boundary, and PlasticFit deforms a generic anatomy template
      with plastic strains and the finite element method until it matches them. The personalised
      surface and volume meshes are exported in the scan's physical coordinates.
    </p>
  </description>
  <launchable type="desktop-id">plasticfit.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <provides>
    <binary>plasticfit</binary>
    <binary>plasticfit-cli</binary>
  </provides>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
